units mm deg

part D = box(40, 40, 140)
part A = box(40, 40, 350)
part C = box(40, 40, 100)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock D at (-300, 300, 0)
  stock A at (-200, 300, 0)
  stock C at (-100, 300, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Tower on Cell {
  T1 "D to the table" {
    pick D
    place D on Table at (300, 100, 0)
  }

  T2 "A to the table" {
    pick A
    place A on Table at (300, -100, 0)
  }

  T3 "C on A" {
    pick C
    place C on A at (300, -100, 350)
  }
}
