// asmc check
// No `units` line: one E0111 per dimension, at its first bare number, counting the others.

part P1 = box(40, 40, 20)
part P2 = box(40, 100, 20)
part P3 = box(120, 40, 10) - cylinder(r: 5, h: 10) @ translate(60, 20, 0)
part P4 = cylinder(r: 15, h: 30)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  // The thesis robot, T = Trans(0,0,d1) Rot(z,theta1) Trans(a2,0,0) Trans(0,0,-d3),
  // with a wrist roll so that the parts keep their yaw while the arm turns.
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2
  stock P1 at (-300, 300, 0)
  stock P2 at (-200, 300, 0)
  stock P3 at (-300, 420, 0)
  stock P4 at (-120, 330, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Sample on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    move P1 to (200, -20, 80)
    place P1 on Table at (200, -20, 0) with compliance
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    move P2 to (280, -20, 80)
    place P2 on Table at (280, -20, 0) with compliance
  }

  AT3 "Assembly of P3 on P1 and P2" {
    pick P3
    move P3 to (200, -20, 100)
    place P3 on P1, P2 at (200, -20, 20)
  }

  AT4 "Assembly of P4 on P2" {
    pick P4
    move P4 to (300, 50, 100)
    place P4 on P2 at (300, 50, 20)
  }
}
