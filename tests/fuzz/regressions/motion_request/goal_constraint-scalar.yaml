start_state:
  joint_state:
    name: [fr3_joint1, fr3_joint2, fr3_joint3, fr3_joint4, fr3_joint5, fr3_joint6, fr3_joint7]
    position: [0, 0, 0, -1.6, 0, 2.2, 0.8]
goal_constraints: [5]
