# Swing from one side of the post to the other (the straight motion is blocked).
start_state:
  joint_state:
    name: [fr3_joint1, fr3_joint2, fr3_joint3, fr3_joint4, fr3_joint5, fr3_joint6, fr3_joint7, fr3_finger_joint1, fr3_finger_joint2]
    position: [-1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8, 0.04, 0.04]
goal_constraints:
  - joint_constraints:
      - {joint_name: fr3_joint1, position: 1.2}
      - {joint_name: fr3_joint2, position: 0.5}
      - {joint_name: fr3_joint3, position: 0.0}
      - {joint_name: fr3_joint4, position: -1.6}
      - {joint_name: fr3_joint5, position: 0.0}
      - {joint_name: fr3_joint6, position: 2.2}
      - {joint_name: fr3_joint7, position: 0.8}
