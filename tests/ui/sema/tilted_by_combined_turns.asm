// asmc check
units mm deg

part P1 = box(40, 40, 20)
part P2 = box(40, 40, 10)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm serial {
    joint j1 revolute z at (0, 0, 400) range -150..150 deg vmax 180 deg/s amax 360 deg/s2
    joint j2 revolute x at (300, 0, 0) range -90..90 deg vmax 180 deg/s amax 360 deg/s2
    joint j3 prismatic -z range 0..300 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-300, 300, 0)
  stock P2 at (-200, 300, 0)
}

program Stack on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    rotate P1 by 90 deg about x
    rotate P1 by 90 deg about z
    rotate P1 by -90 deg about x
    place P1 on Table at (250, -20, 0)
  }

  AT2 "Assembly of P2 on P1" {
    pick P2
    place P2 on P1 at (250, -20, 20)
  }
}
