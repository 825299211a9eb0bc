// Parts from CAD meshes (docs/geometry.md, section 11): a bracket and a motor
// housing whose faces are all horizontal or vertical (made exact prisms), and
// a shaft lying on its side (a parry3d body), pushed along +x onto its
// cradle. The collar stands beside the shaft in plan, their footprints apart,
// but in the way of the push: the planner finds that the shaft goes first.
// The meshes are binary STL files that tests/meshes.rs generates.
units mm deg

include "cells/thesis.asm"

part Plate = box(240, 120, 10)
// An L, 60 by 50 mm, standing 40 mm tall.
part Bracket = mesh("meshes/bracket.stl")
// A flange (r 30 mm, 8 mm) under a body (r 22 mm, 50 mm), 48 facets around.
part Housing = mesh("meshes/housing.stl")
part Cradle = box(40, 20, 14)
// A 12 mm shaft, 80 mm long, its axis along x at 6 mm above its bottom.
part Shaft = mesh("meshes/shaft.stl")
part Collar = box(10, 30, 20)

workcell Cell {
  gripper Grip opening 0..130 actuation 0.2 s
  stock Plate at (-350, 60, 0)
  stock Bracket at (-200, 300, 0)
  stock Housing at (-60, 330, 0)
  stock Cradle at (-450, 300, 0)
  stock Shaft at (-300, 420, 0)
  stock Collar at (-400, 350, 0)
}

program Motor on Cell {
  AT1 "The plate on the table" {
    pick Plate
    move Plate to (200, -60, 80)
    place Plate on Table at (200, -60, 0)
  }

  AT2 "The bracket on the plate" {
    pick Bracket
    move Bracket to (375, -55, 100)
    place Bracket on Plate at (375, -55, 10)
  }

  AT3 "The housing on the plate" {
    pick Housing
    move Housing to (405, 30, 120)
    place Housing on Plate at (405, 30, 10)
  }

  AT4 "The cradle on the plate" {
    pick Cradle
    move Cradle to (250, -10, 80)
    place Cradle on Plate at (250, -10, 10)
  }

  AT5 "The shaft pushed along +x onto the cradle" {
    pick Shaft
    move Shaft to (190, 0, 100)
    place Shaft on Cradle at (240, 0, 24) along x
  }

  AT6 "The collar behind the shaft" {
    pick Collar
    move Collar to (205, -15, 80)
    place Collar on Plate at (205, -15, 10)
  }
}
