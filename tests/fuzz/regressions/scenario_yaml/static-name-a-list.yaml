name: crate
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
duration: 5
static:
  - {name: [table], centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03]}
