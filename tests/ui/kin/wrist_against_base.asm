// asmc compile --rate 10 -o /dev/null
// Self-collision: the UR5e's home folds the elbow 160° with its upper arm
// straight up and wrist 2 at 180°, which turns the wrist, and the gripper on
// it, back into the robot's own base. The move out of home starts blocked:
// E0304 names the gripper's body and `Arm/base`.
units mm deg

part P = box(40, 40, 20)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm ur5e {
    tool (0, 0, 150)
  }
  gripper Grip opening 0..80 actuation 0.2 s
  stock P at (-400, 200, 0)
  home base 0, shoulder -90 deg, elbow 160 deg, wrist1 0, wrist2 180 deg, wrist3 0
}

program Fold on Cell {
  T "Out of home" {
    pick P
    place P on Table at (-300, -300, 0)
  }
}
