# replan test scene for the FR3: a table, a post and a ball in front of the robot.
world:
  collision_objects:
    - id: table
      primitives:
        - type: box
          dimensions: [0.6, 1.2, 0.04]
      primitive_poses:
        - position: [0.55, 0.0, -0.02]
          orientation: [0, 0, 0, 1]
    - id: post
      primitives:
        - type: cylinder
          dimensions: [0.7, 0.05]
      primitive_poses:
        - position: [0.55, 0.0, 0.35]
          orientation: [0, 0, 0, 1]
    - id: ball
      primitives:
        - type: sphere
          dimensions: [0.08]
      primitive_poses:
        - position: [0.35, 0.35, 0.75]
          orientation: [0, 0, 0, 1]
