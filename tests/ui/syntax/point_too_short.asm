// asmc check
units mm deg
workcell Cell {
  stock P1 at (1, 2)
}
