// asmc plan
units mm deg

// A C-shaped holder open to +x, and a key that fills its slot.
part Holder = box(60, 40, 10) + box(60, 40, 10) @ translate(0, 0, 20) + box(10, 40, 30)
part Key = box(50, 40, 10)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock Holder at (-300, 300, 0)
  stock Key at (-150, 300, 0)
}

program Slot on Cell {
  AT1 "Fixing of Holder to Table" {
    pick Holder
    place Holder on Table at (200, -20, 0)
  }

  AT2 "Insertion of Key into Holder" {
    pick Key
    place Key on Holder at (210, -20, 10)
  }
}
