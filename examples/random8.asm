// The assembly of eight random parts of the thesis (Figure 6.4, tasks in 6.2.1).
// A staircase of bridges: P5 spans P3 and P4, P6 spans P5 and P2, P7 spans P6
// and P1, and P8 stands on P7. Taught order: P1, ..., P8.
units mm deg

part P1 = prism([(0, 0), (40, 0), (40, 40), (20, 50), (0, 40)], h: 40)
part P2 = box(40, 40, 30)
part P3 = box(40, 40, 20)
part P4 = box(40, 40, 20)
part P5 = box(80, 40, 10) - cylinder(r: 5, h: 10) @ translate(40, 20, 0)
part P6 = box(90, 40, 10)
part P7 = box(70, 40, 10)
part P8 = cylinder(r: 15, h: 20)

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
  stock P1 at (-420, 250, 0)
  stock P2 at (-340, 250, 0)
  stock P3 at (-260, 250, 0)
  stock P4 at (-180, 250, 0)
  stock P5 at (-420, 350, 0)
  stock P6 at (-300, 350, 0)
  stock P7 at (-180, 350, 0)
  stock P8 at (-60, 400, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Random8 on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (360, -20, 0) with compliance
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    place P2 on Table at (310, -20, 0) with compliance
  }

  AT3 "Fixing of P3 to Table" {
    pick P3
    place P3 on Table at (200, -20, 0) with compliance
  }

  AT4 "Fixing of P4 to Table" {
    pick P4
    place P4 on Table at (260, -20, 0) with compliance
  }

  AT5 "Assembly of P5 on P4 and P3" {
    pick P5
    place P5 on P4, P3 at (210, -20, 20)
  }

  AT6 "Assembly of P6 on P5 and P2" {
    pick P6
    place P6 on P5, P2 at (250, -20, 30)
  }

  AT7 "Assembly of P7 on P6 and P1" {
    pick P7
    place P7 on P6, P1 at (320, -20, 40)
  }

  AT8 "Assembly of P8 on P7" {
    pick P8
    place P8 on P7 at (355, 0, 50)
  }
}
