name: crate
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
duration: 5
obstacles:
  - {name: crate, shape: [box]}
