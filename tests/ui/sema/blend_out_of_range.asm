// asmc check
units mm deg

part P1 = box(40, 40, 20)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-300, 300, 0)
}

// A program's default radius past 2 m, a move's below 0 and in degrees.
program Blends on Cell blend 3 m {
  AT1 "Fixing of P1 to Table" {
    pick P1
    move P1 via (0, 300, 150) to (250, -20, 80) blend -5 mm
    move P1 via (100, 200, 150) to (250, -20, 80) blend 10 deg
    place P1 on Table at (250, -20, 0)
  }
}
