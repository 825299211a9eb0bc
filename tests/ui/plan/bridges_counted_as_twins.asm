// asmc plan
// Two rails and 27 bridges, each resting on both: no part comes before all
// others, and the bridges can go in any of 27! orders. The bridges are twins
// (the same parts below, none above): counted as a chain, times 27!, at once.
units mm deg

part RailA = box(700, 20, 10)
part RailB = box(700, 20, 10)
part Bridge0 = box(20, 60, 10)
part Bridge1 = box(20, 60, 10)
part Bridge2 = box(20, 60, 10)
part Bridge3 = box(20, 60, 10)
part Bridge4 = box(20, 60, 10)
part Bridge5 = box(20, 60, 10)
part Bridge6 = box(20, 60, 10)
part Bridge7 = box(20, 60, 10)
part Bridge8 = box(20, 60, 10)
part Bridge9 = box(20, 60, 10)
part Bridge10 = box(20, 60, 10)
part Bridge11 = box(20, 60, 10)
part Bridge12 = box(20, 60, 10)
part Bridge13 = box(20, 60, 10)
part Bridge14 = box(20, 60, 10)
part Bridge15 = box(20, 60, 10)
part Bridge16 = box(20, 60, 10)
part Bridge17 = box(20, 60, 10)
part Bridge18 = box(20, 60, 10)
part Bridge19 = box(20, 60, 10)
part Bridge20 = box(20, 60, 10)
part Bridge21 = box(20, 60, 10)
part Bridge22 = box(20, 60, 10)
part Bridge23 = box(20, 60, 10)
part Bridge24 = box(20, 60, 10)
part Bridge25 = box(20, 60, 10)
part Bridge26 = box(20, 60, 10)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock RailA at (-700, 500, 0)
  stock RailB at (-700, 540, 0)
  stock Bridge0 at (-700, 300, 0)
  stock Bridge1 at (-675, 300, 0)
  stock Bridge2 at (-650, 300, 0)
  stock Bridge3 at (-625, 300, 0)
  stock Bridge4 at (-600, 300, 0)
  stock Bridge5 at (-575, 300, 0)
  stock Bridge6 at (-550, 300, 0)
  stock Bridge7 at (-525, 300, 0)
  stock Bridge8 at (-500, 300, 0)
  stock Bridge9 at (-475, 300, 0)
  stock Bridge10 at (-450, 300, 0)
  stock Bridge11 at (-425, 300, 0)
  stock Bridge12 at (-400, 300, 0)
  stock Bridge13 at (-375, 300, 0)
  stock Bridge14 at (-350, 300, 0)
  stock Bridge15 at (-325, 300, 0)
  stock Bridge16 at (-300, 300, 0)
  stock Bridge17 at (-275, 300, 0)
  stock Bridge18 at (-250, 300, 0)
  stock Bridge19 at (-225, 300, 0)
  stock Bridge20 at (-200, 300, 0)
  stock Bridge21 at (-175, 300, 0)
  stock Bridge22 at (-150, 300, 0)
  stock Bridge23 at (-125, 300, 0)
  stock Bridge24 at (-100, 300, 0)
  stock Bridge25 at (-75, 300, 0)
  stock Bridge26 at (-50, 300, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Bridges on Cell {
  AT_A {
    pick RailA
    place RailA on Table at (-350, -200, 0)
  }
  AT_B {
    pick RailB
    place RailB on Table at (-350, -160, 0)
  }
  AT0 {
    pick Bridge0
    place Bridge0 on RailA, RailB at (-345, -200, 10)
  }
  AT1 {
    pick Bridge1
    place Bridge1 on RailA, RailB at (-320, -200, 10)
  }
  AT2 {
    pick Bridge2
    place Bridge2 on RailA, RailB at (-295, -200, 10)
  }
  AT3 {
    pick Bridge3
    place Bridge3 on RailA, RailB at (-270, -200, 10)
  }
  AT4 {
    pick Bridge4
    place Bridge4 on RailA, RailB at (-245, -200, 10)
  }
  AT5 {
    pick Bridge5
    place Bridge5 on RailA, RailB at (-220, -200, 10)
  }
  AT6 {
    pick Bridge6
    place Bridge6 on RailA, RailB at (-195, -200, 10)
  }
  AT7 {
    pick Bridge7
    place Bridge7 on RailA, RailB at (-170, -200, 10)
  }
  AT8 {
    pick Bridge8
    place Bridge8 on RailA, RailB at (-145, -200, 10)
  }
  AT9 {
    pick Bridge9
    place Bridge9 on RailA, RailB at (-120, -200, 10)
  }
  AT10 {
    pick Bridge10
    place Bridge10 on RailA, RailB at (-95, -200, 10)
  }
  AT11 {
    pick Bridge11
    place Bridge11 on RailA, RailB at (-70, -200, 10)
  }
  AT12 {
    pick Bridge12
    place Bridge12 on RailA, RailB at (-45, -200, 10)
  }
  AT13 {
    pick Bridge13
    place Bridge13 on RailA, RailB at (-20, -200, 10)
  }
  AT14 {
    pick Bridge14
    place Bridge14 on RailA, RailB at (5, -200, 10)
  }
  AT15 {
    pick Bridge15
    place Bridge15 on RailA, RailB at (30, -200, 10)
  }
  AT16 {
    pick Bridge16
    place Bridge16 on RailA, RailB at (55, -200, 10)
  }
  AT17 {
    pick Bridge17
    place Bridge17 on RailA, RailB at (80, -200, 10)
  }
  AT18 {
    pick Bridge18
    place Bridge18 on RailA, RailB at (105, -200, 10)
  }
  AT19 {
    pick Bridge19
    place Bridge19 on RailA, RailB at (130, -200, 10)
  }
  AT20 {
    pick Bridge20
    place Bridge20 on RailA, RailB at (155, -200, 10)
  }
  AT21 {
    pick Bridge21
    place Bridge21 on RailA, RailB at (180, -200, 10)
  }
  AT22 {
    pick Bridge22
    place Bridge22 on RailA, RailB at (205, -200, 10)
  }
  AT23 {
    pick Bridge23
    place Bridge23 on RailA, RailB at (230, -200, 10)
  }
  AT24 {
    pick Bridge24
    place Bridge24 on RailA, RailB at (255, -200, 10)
  }
  AT25 {
    pick Bridge25
    place Bridge25 on RailA, RailB at (280, -200, 10)
  }
  AT26 {
    pick Bridge26
    place Bridge26 on RailA, RailB at (305, -200, 10)
  }
}
