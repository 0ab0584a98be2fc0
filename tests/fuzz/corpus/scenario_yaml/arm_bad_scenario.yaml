# A scenario with a bad obstacle radius (tests/cli_tests.cmake: arm errors name the field).
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
obstacles:
  - name: ball
    shape: sphere
    radius: -0.1
    waypoints: [[0, 0.6, 0, 0.3]]
