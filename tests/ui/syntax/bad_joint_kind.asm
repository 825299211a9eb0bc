// asmc check
units mm deg
workcell Cell {
  robot Arm cylindrical {
    d1 600
    joint theta1 rotary z range -170..170 deg
  }
}
