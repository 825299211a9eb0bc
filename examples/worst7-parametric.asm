// The worst case of examples/worst7.asm, written with constants, a frame and
// the shared cell of examples/cells/thesis.asm: blocks and cylinders
// alternate along a row, 60 mm apart. Its plan, trajectory and resequenced
// programs equal the numeric original's.
units mm deg

include "cells/thesis.asm"

const pitch = 60 mm
const block = 40 mm

// The first block's corner; the row runs along +x.
frame Row at (200, -20, 0)

solid Block = box(block, block, 20)
solid Round = cylinder(r: block / 2, h: 30)

part P1 = Block
part P2 = Round
part P3 = Block
part P4 = Round
part P5 = Block
part P6 = Round
part P7 = Block

workcell Cell {
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-420, 250, 0)
  stock P2 at (-320, 270, 0)
  stock P3 at (-260, 250, 0)
  stock P4 at (-160, 270, 0)
  stock P5 at (-420, 350, 0)
  stock P6 at (-320, 370, 0)
  stock P7 at (-260, 350, 0)
}

program Worst7 on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (0, 0, 0) in Row with compliance
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    place P2 on Table at (pitch + block / 2, block / 2, 0) in Row with compliance
  }

  AT3 "Fixing of P3 to Table" {
    pick P3
    place P3 on Table at (2 * pitch, 0, 0) in Row with compliance
  }

  AT4 "Fixing of P4 to Table" {
    pick P4
    place P4 on Table at (3 * pitch + block / 2, block / 2, 0) in Row with compliance
  }

  AT5 "Fixing of P5 to Table" {
    pick P5
    place P5 on Table at (4 * pitch, 0, 0) in Row with compliance
  }

  AT6 "Fixing of P6 to Table" {
    pick P6
    place P6 on Table at (5 * pitch + block / 2, block / 2, 0) in Row with compliance
  }

  AT7 "Fixing of P7 to Table" {
    pick P7
    place P7 on Table at (6 * pitch, 0, 0) in Row with compliance
  }
}
