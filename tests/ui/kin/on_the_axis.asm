// asmc compile --rate 10 -o /dev/null
// P2 waits on the robot's axis, where its base angle is undefined (E0301); but
// a real column stands there, and P2's stock is inside it: the collision,
// at 0 s, comes first (E0304).
units mm deg

part P1 = box(40, 40, 20)
part P2 = box(40, 40, 10)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 0..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-300, 300, 0)
  stock P2 at (-20, -20, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Stack on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (250, -20, 0)
  }

  AT2 "Assembly of P2 on P1" {
    pick P2
    place P2 on P1 at (250, -20, 20)
  }
}
