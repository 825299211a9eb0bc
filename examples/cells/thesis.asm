// The cell of the thesis' examples (chapters 4 to 6): a 1.2 m table and the
// cylindrical robot. A program includes it and continues the workcell with
// its gripper and its stocks: `workcell Cell { gripper … stock … }`.
units mm deg

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  // The thesis robot, T = Trans(0,0,d1) Rot(z,theta1) Trans(a2,0,0) Trans(0,0,-d3),
  // with a wrist roll so that the parts keep their yaw while the arm turns.
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  home theta1 0, a2 300, d3 0, roll 0
}
