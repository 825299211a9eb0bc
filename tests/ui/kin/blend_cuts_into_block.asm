// asmc compile --rate 10 -o /dev/null
// P1's move climbs over a 240 mm block and comes down: rounded within 200 mm,
// the corner over the block cuts into it (E0304, the help naming `blend`).
units mm deg

part P1 = box(40, 40, 20)
part P2 = box(40, 100, 20)
// A bar with a through hole over the gap between P1 and P2.
part P3 = box(120, 40, 10) - cylinder(r: 5, h: 10) @ translate(60, 20, 0)
part P4 = cylinder(r: 15, h: 30)
part Block = box(40, 40, 240)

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
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-300, 300, 0)
  stock P2 at (-200, 300, 0)
  stock P3 at (-300, 420, 0)
  stock P4 at (-120, 330, 0)
  stock Block at (-300, -300, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Sample on Cell {
  AT0 "A tall block where P1's move climbs over" {
    pick Block
    move Block to (180, 326.4, 260)
    place Block on Table at (180, 326.4, 0)
  }

  AT1 "Fixing of P1 to Table" {
    pick P1
    move P1 via (-20, 380, 50), (180, 326.4, 300), (326.4, 180, 50) to (200, -20, 80) blend 200 mm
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
