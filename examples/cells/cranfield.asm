// The Cranfield cell of the thesis: a 1.2 m table, the cylindrical robot with
// a wrist roll, and a parallel gripper. A program includes it and continues
// the workcell with its own stocks: `workcell Cranfield { stock … }`.
units mm deg

// The feeder the small parts wait in, at the table's back left.
frame Feeder at (-200, 220, 0)

workcell Cranfield {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    // A wrist roll, so that a program can turn its parts.
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  home theta1 0, a2 300, d3 0, roll 0
}
