// asmc check
units mm deg
workcell Cell {
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax: 90 deg/s amax 180 deg/s2
  }
}
