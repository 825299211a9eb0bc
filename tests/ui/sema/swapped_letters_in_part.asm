// asmc check
// Two letters swapped are one edit: `Blot1` is taken for `Bolt1`.
units mm deg

part P1 = box(40, 40, 20)
part Bolt1 = box(40, 40, 10)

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
  stock Bolt1 at (-200, 300, 0)
}

program Stack on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (250, -20, 0)
  }

  AT2 "Assembly of Bolt1 on P1" {
    pick Blot1
    place Bolt1 on P1 at (250, -20, 20)
  }
}
