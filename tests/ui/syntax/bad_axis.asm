// asmc check
units mm deg
workcell Cell {
  robot Arm serial {
    joint j1 revolute w range -170..170 deg
  }
}
