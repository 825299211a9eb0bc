// asmc check
// The workcell's `}` is missing (a `}` in a comment or a string does not count).
units mm deg
workcell Cell {
  table Table = box(800, 800, 20) @ translate(-400, -400, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
  }
  // }
  gripper Grip opening 0..80

program P on Cell {
  AT1 "}" {
    pick P1
    place P1 on Table at (200, -20, 0)
  }
}
