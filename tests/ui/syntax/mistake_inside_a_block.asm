// asmc check
// A misspelt operation in a block, with a `}` missing later: the misspelling is reported.
units mm deg
program P on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    plase P1 on Table at (200, -20, 0)
  }
  AT2 {
    pick P2
