name: post
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
duration: 3
obstacles:
  - {name: post, shape: cylinder, radius: 0.05, half_height: 0.3, rpy: [0.1, 0, 0],
     swing: {pivot: [0.6, 0, 1.2], length: 0.7, amplitude: -0.5, period: 2}}
