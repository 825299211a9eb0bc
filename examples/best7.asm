// The best case of the thesis (Figure 6.6): seven plates stacked face to face,
// each on the one before. Only one sequence is feasible.
units mm deg

part P1 = box(140, 140, 10)
part P2 = box(120, 120, 10)
part P3 = box(100, 100, 10)
part P4 = box(80, 80, 10)
part P5 = box(60, 60, 10)
part P6 = box(40, 40, 10)
part P7 = box(20, 20, 10)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..150 actuation 0.2 s
  stock P1 at (-450, 250, 0)
  stock P2 at (-290, 250, 0)
  stock P3 at (-150, 250, 0)
  stock P4 at (-450, 420, 0)
  stock P5 at (-350, 420, 0)
  stock P6 at (-270, 420, 0)
  stock P7 at (-210, 420, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Best7 on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (230, -70, 0) with compliance
  }

  AT2 "Assembly of P2 on P1" {
    pick P2
    place P2 on P1 at (240, -60, 10)
  }

  AT3 "Assembly of P3 on P2" {
    pick P3
    place P3 on P2 at (250, -50, 20)
  }

  AT4 "Assembly of P4 on P3" {
    pick P4
    place P4 on P3 at (260, -40, 30)
  }

  AT5 "Assembly of P5 on P4" {
    pick P5
    place P5 on P4 at (270, -30, 40)
  }

  AT6 "Assembly of P6 on P5" {
    pick P6
    place P6 on P5 at (280, -20, 50)
  }

  AT7 "Assembly of P7 on P6" {
    pick P7
    place P7 on P6 at (290, -10, 60)
  }
}
