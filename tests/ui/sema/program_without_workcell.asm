// asmc check
units mm deg

part P1 = box(40, 40, 20)
part P2 = box(40, 40, 10)

program Stack on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    place P1 on Table at (250, -20, 0)
  }

  AT2 "Assembly of P2 on P1" {
    pick P2
    place P2 on P1 at (250, -20, 20)
  }
}
