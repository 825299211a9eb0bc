// asmc check
// The first task's `}` is missing: the error is at its `{`, not at AT2.
units mm deg
program P on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (200, -20, 0)

  AT2 "Fixing of P2 to Table" {
    pick P2
    place P2 on Table at (280, -20, 0)
  }
}
