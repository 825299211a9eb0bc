// asmc plan
units mm deg

// A post, a plate on it overhanging to +x, and a block taught last, under the overhang.
part Post = box(40, 40, 40)
part Plate = box(120, 40, 10)
part Block = box(40, 40, 20)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock Post at (-300, 300, 0)
  stock Plate at (-300, 420, 0)
  stock Block at (-150, 300, 0)
}

program Overhang on Cell {
  AT1 "Fixing of Post to Table" {
    pick Post
    place Post on Table at (200, -20, 0)
  }

  AT2 "Assembly of Plate on Post" {
    pick Plate
    place Plate on Post at (200, -20, 40)
  }

  AT3 "Fixing of Block under the Plate" {
    pick Block
    place Block on Table at (280, -20, 0)
  }
}
