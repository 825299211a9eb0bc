// The worst case of the thesis (Figure 6.7): seven parts side by side on the
// table, none above another. Every one of the 7! = 5040 orders is feasible.
units mm deg

part P1 = box(40, 40, 20)
part P2 = cylinder(r: 20, h: 30)
part P3 = box(40, 40, 20)
part P4 = cylinder(r: 20, h: 30)
part P5 = box(40, 40, 20)
part P6 = cylinder(r: 20, h: 30)
part P7 = box(40, 40, 20)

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
  stock P2 at (-320, 270, 0)
  stock P3 at (-260, 250, 0)
  stock P4 at (-160, 270, 0)
  stock P5 at (-420, 350, 0)
  stock P6 at (-320, 370, 0)
  stock P7 at (-260, 350, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Worst7 on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (200, -20, 0) with compliance
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    place P2 on Table at (280, 0, 0) with compliance
  }

  AT3 "Fixing of P3 to Table" {
    pick P3
    place P3 on Table at (320, -20, 0) with compliance
  }

  AT4 "Fixing of P4 to Table" {
    pick P4
    place P4 on Table at (400, 0, 0) with compliance
  }

  AT5 "Fixing of P5 to Table" {
    pick P5
    place P5 on Table at (440, -20, 0) with compliance
  }

  AT6 "Fixing of P6 to Table" {
    pick P6
    place P6 on Table at (520, 0, 0) with compliance
  }

  AT7 "Fixing of P7 to Table" {
    pick P7
    place P7 on Table at (560, -20, 0) with compliance
  }
}
