// asmc check
units mm deg
program P on Cell {
  AT1 'Fixing of P1 to Table' {
    pick P1
  }
}
