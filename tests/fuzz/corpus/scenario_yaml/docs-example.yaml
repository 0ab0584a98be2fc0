name: crate
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]      # joint values
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
duration: 5                                      # a run that has not arrived by then fails
static:                                          # known boxes (the planner's map has them)
  - {name: table, centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03], rpy: [0, 0, 0]}
obstacles:                                       # unknown to the planner: seen by the camera
  - name: crate
    shape: box                                   # box (half_extents), sphere (radius), cylinder (radius, half_height)
    half_extents: [0.08, 0.08, 0.08]
    waypoints: [[0, 0.7, 0.1, 0.25], [4, 0.7, -1.2, 0.25]]   # [t, x, y, z], piecewise linear
  - name: ball
    shape: sphere
    radius: 0.08
    swing: {pivot: [0.7, 0, 1.0], axis: [1, 0, 0], length: 0.6, amplitude: 0.4, period: 3, phase: 0}
camera: {position: [1.7, 0.3, 1.3], target: [0.45, 0, 0.2], up: [0, 0, 1], fov_y: 1.1,
         width: 160, height: 120, min_range: 0.05, max_range: 3, noise_stddev: 0.002, noise_clamp: 3}
variation: {time_shift: 0.3, offset: 0.02, speed_scale: 0.2, size_scale: 0.1, joints: 0.05}
