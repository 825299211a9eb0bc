// The staircase of bridges of examples/random8.asm, written with constants,
// a frame and the shared cell of examples/cells/thesis.asm: each bridge is
// placed in the frame of the block it starts on. Its plan, trajectory and
// resequenced programs equal the numeric original's.
units mm deg

include "cells/thesis.asm"

const depth = 40 mm
const deck = 10 mm

// Where the row of blocks starts, P3's corner.
frame Site at (200, -20, 0)

part P1 = prism([(0, 0), (40, 0), (40, 40), (20, 50), (0, 40)], h: 40)
part P2 = box(40, depth, 30)
part P3 = box(40, depth, 20)
part P4 = box(40, depth, 20)
part P5 = box(80, depth, deck) - cylinder(r: 5, h: deck) @ translate(40, depth / 2, 0)
part P6 = box(90, depth, deck)
part P7 = box(70, depth, deck)
part P8 = cylinder(r: 15, h: 20)

workcell Cell {
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-420, 250, 0)
  stock P2 at (-340, 250, 0)
  stock P3 at (-260, 250, 0)
  stock P4 at (-180, 250, 0)
  stock P5 at (-420, 350, 0)
  stock P6 at (-300, 350, 0)
  stock P7 at (-180, 350, 0)
  stock P8 at (-60, 400, 0)
}

program Random8 on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (160, 0, 0) in Site with compliance
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    place P2 on Table at (110, 0, 0) in Site with compliance
  }

  AT3 "Fixing of P3 to Table" {
    pick P3
    place P3 on Table at (0, 0, 0) in Site with compliance
  }

  AT4 "Fixing of P4 to Table" {
    pick P4
    place P4 on Table at (60, 0, 0) in Site with compliance
  }

  AT5 "Assembly of P5 on P4 and P3" {
    pick P5
    place P5 on P4, P3 at (10, 0, 20) in P3
  }

  AT6 "Assembly of P6 on P5 and P2" {
    pick P6
    place P6 on P5, P2 at (40, 0, deck) in P5
  }

  AT7 "Assembly of P7 on P6 and P1" {
    pick P7
    place P7 on P6, P1 at (70, 0, deck) in P6
  }

  AT8 "Assembly of P8 on P7" {
    pick P8
    place P8 on P7 at (35, depth / 2, deck) in P7
  }
}
