// asmc check
units mm deg
program P on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (200, -20, 0) with compliance along -x
  }
}
