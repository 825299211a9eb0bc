// asmc check
// A motor housing of 520 facets tilted by 30 degrees: concave, slanted, 4160
// triangles, more than the convex decomposition takes.
units mm deg

part P1 = box(40, 40, 20)
part P2 = box(40, 40, 20)
part P3 = mesh("meshes/large.stl")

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
  stock P2 at (-200, 300, 0)
  stock P3 at (-300, 420, 0)
}

program Bridge on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (200, -20, 0)
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    place P2 on Table at (280, -20, 0)
  }

  AT3 "Assembly of P3 on P1 and P2" {
    pick P3
    place P3 on P1, P2 at (200, -20, 20)
  }
}
