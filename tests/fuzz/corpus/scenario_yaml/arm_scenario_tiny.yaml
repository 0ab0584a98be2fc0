# A crate carried across the FR3's path at a table (tests: scenario files, arm experiments).
name: crate
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
duration: 5
static:
  - {name: table, centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03]}
obstacles:
  - name: crate
    shape: box
    half_extents: [0.08, 0.08, 0.08]
    waypoints: [[0, 0.7, 0.1, 0.25], [4, 0.7, -1.2, 0.25]]
camera: {position: [1.7, 0.3, 1.3], target: [0.45, 0, 0.2], fov_y: 1.1}
variation: {time_shift: 0.3, offset: 0.02, size_scale: 0.1}
