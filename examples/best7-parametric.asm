// The best case of examples/best7.asm, written with constants, frames and the
// shared cell of examples/cells/thesis.asm: each plate 20 mm narrower than the
// one under it, placed in that one's frame. Its plan, trajectory and
// resequenced program equal the numeric original's.
units mm deg

include "cells/thesis.asm"

const plate = 10 mm
const widest = 140 mm
const step = 20 mm

part P1 = box(widest, widest, plate)
part P2 = box(widest - step, widest - step, plate)
part P3 = box(widest - 2 * step, widest - 2 * step, plate)
part P4 = box(widest - 3 * step, widest - 3 * step, plate)
part P5 = box(widest - 4 * step, widest - 4 * step, plate)
part P6 = box(widest - 5 * step, widest - 5 * step, plate)
part P7 = box(widest - 6 * step, widest - 6 * step, plate)

workcell Cell {
  gripper Grip opening 0..150 actuation 0.2 s
  stock P1 at (-450, 250, 0)
  stock P2 at (-290, 250, 0)
  stock P3 at (-150, 250, 0)
  stock P4 at (-450, 420, 0)
  stock P5 at (-350, 420, 0)
  stock P6 at (-270, 420, 0)
  stock P7 at (-210, 420, 0)
}

program Best7 on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (230, -70, 0) with compliance
  }

  AT2 "Assembly of P2 on P1" {
    pick P2
    place P2 on P1 at (step / 2, step / 2, plate) in P1
  }

  AT3 "Assembly of P3 on P2" {
    pick P3
    place P3 on P2 at (step / 2, step / 2, plate) in P2
  }

  AT4 "Assembly of P4 on P3" {
    pick P4
    place P4 on P3 at (step / 2, step / 2, plate) in P3
  }

  AT5 "Assembly of P5 on P4" {
    pick P5
    place P5 on P4 at (step / 2, step / 2, plate) in P4
  }

  AT6 "Assembly of P6 on P5" {
    pick P6
    place P6 on P5 at (step / 2, step / 2, plate) in P5
  }

  AT7 "Assembly of P7 on P6" {
    pick P7
    place P7 on P6 at (step / 2, step / 2, plate) in P6
  }
}
