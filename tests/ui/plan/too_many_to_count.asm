// asmc plan --sequences --limit 2
// 27 piers in a row, a span across each two neighbours (the first on one) and
// a cap on each span: no part comes before all others, no two parts have the
// same parts below and above them, and the 27 piers stand free of each other,
// so some size of partial assembly has at least C(27, 13) = 20 058 300 of
// them. Counting over the lattice of partial assemblies is refused at once
// (W0403); listing works.
units mm deg

part Pier0 = box(20, 20, 10)
part Pier1 = box(20, 20, 10)
part Pier2 = box(20, 20, 10)
part Pier3 = box(20, 20, 10)
part Pier4 = box(20, 20, 10)
part Pier5 = box(20, 20, 10)
part Pier6 = box(20, 20, 10)
part Pier7 = box(20, 20, 10)
part Pier8 = box(20, 20, 10)
part Pier9 = box(20, 20, 10)
part Pier10 = box(20, 20, 10)
part Pier11 = box(20, 20, 10)
part Pier12 = box(20, 20, 10)
part Pier13 = box(20, 20, 10)
part Pier14 = box(20, 20, 10)
part Pier15 = box(20, 20, 10)
part Pier16 = box(20, 20, 10)
part Pier17 = box(20, 20, 10)
part Pier18 = box(20, 20, 10)
part Pier19 = box(20, 20, 10)
part Pier20 = box(20, 20, 10)
part Pier21 = box(20, 20, 10)
part Pier22 = box(20, 20, 10)
part Pier23 = box(20, 20, 10)
part Pier24 = box(20, 20, 10)
part Pier25 = box(20, 20, 10)
part Pier26 = box(20, 20, 10)
part Span0 = box(15, 10, 10)
part Span1 = box(15, 10, 10)
part Span2 = box(15, 10, 10)
part Span3 = box(15, 10, 10)
part Span4 = box(15, 10, 10)
part Span5 = box(15, 10, 10)
part Span6 = box(15, 10, 10)
part Span7 = box(15, 10, 10)
part Span8 = box(15, 10, 10)
part Span9 = box(15, 10, 10)
part Span10 = box(15, 10, 10)
part Span11 = box(15, 10, 10)
part Span12 = box(15, 10, 10)
part Span13 = box(15, 10, 10)
part Span14 = box(15, 10, 10)
part Span15 = box(15, 10, 10)
part Span16 = box(15, 10, 10)
part Span17 = box(15, 10, 10)
part Span18 = box(15, 10, 10)
part Span19 = box(15, 10, 10)
part Span20 = box(15, 10, 10)
part Span21 = box(15, 10, 10)
part Span22 = box(15, 10, 10)
part Span23 = box(15, 10, 10)
part Span24 = box(15, 10, 10)
part Span25 = box(15, 10, 10)
part Span26 = box(15, 10, 10)
part Cap0 = box(5, 5, 10)
part Cap1 = box(5, 5, 10)
part Cap2 = box(5, 5, 10)
part Cap3 = box(5, 5, 10)
part Cap4 = box(5, 5, 10)
part Cap5 = box(5, 5, 10)
part Cap6 = box(5, 5, 10)
part Cap7 = box(5, 5, 10)
part Cap8 = box(5, 5, 10)
part Cap9 = box(5, 5, 10)
part Cap10 = box(5, 5, 10)
part Cap11 = box(5, 5, 10)
part Cap12 = box(5, 5, 10)
part Cap13 = box(5, 5, 10)
part Cap14 = box(5, 5, 10)
part Cap15 = box(5, 5, 10)
part Cap16 = box(5, 5, 10)
part Cap17 = box(5, 5, 10)
part Cap18 = box(5, 5, 10)
part Cap19 = box(5, 5, 10)
part Cap20 = box(5, 5, 10)
part Cap21 = box(5, 5, 10)
part Cap22 = box(5, 5, 10)
part Cap23 = box(5, 5, 10)
part Cap24 = box(5, 5, 10)
part Cap25 = box(5, 5, 10)
part Cap26 = box(5, 5, 10)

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
  stock Pier0 at (-700, 300, 0)
  stock Pier1 at (-675, 300, 0)
  stock Pier2 at (-650, 300, 0)
  stock Pier3 at (-625, 300, 0)
  stock Pier4 at (-600, 300, 0)
  stock Pier5 at (-575, 300, 0)
  stock Pier6 at (-550, 300, 0)
  stock Pier7 at (-525, 300, 0)
  stock Pier8 at (-500, 300, 0)
  stock Pier9 at (-475, 300, 0)
  stock Pier10 at (-450, 300, 0)
  stock Pier11 at (-425, 300, 0)
  stock Pier12 at (-400, 300, 0)
  stock Pier13 at (-375, 300, 0)
  stock Pier14 at (-350, 300, 0)
  stock Pier15 at (-325, 300, 0)
  stock Pier16 at (-300, 300, 0)
  stock Pier17 at (-275, 300, 0)
  stock Pier18 at (-250, 300, 0)
  stock Pier19 at (-225, 300, 0)
  stock Pier20 at (-200, 300, 0)
  stock Pier21 at (-175, 300, 0)
  stock Pier22 at (-150, 300, 0)
  stock Pier23 at (-125, 300, 0)
  stock Pier24 at (-100, 300, 0)
  stock Pier25 at (-75, 300, 0)
  stock Pier26 at (-50, 300, 0)
  stock Span0 at (-700, 340, 0)
  stock Span1 at (-675, 340, 0)
  stock Span2 at (-650, 340, 0)
  stock Span3 at (-625, 340, 0)
  stock Span4 at (-600, 340, 0)
  stock Span5 at (-575, 340, 0)
  stock Span6 at (-550, 340, 0)
  stock Span7 at (-525, 340, 0)
  stock Span8 at (-500, 340, 0)
  stock Span9 at (-475, 340, 0)
  stock Span10 at (-450, 340, 0)
  stock Span11 at (-425, 340, 0)
  stock Span12 at (-400, 340, 0)
  stock Span13 at (-375, 340, 0)
  stock Span14 at (-350, 340, 0)
  stock Span15 at (-325, 340, 0)
  stock Span16 at (-300, 340, 0)
  stock Span17 at (-275, 340, 0)
  stock Span18 at (-250, 340, 0)
  stock Span19 at (-225, 340, 0)
  stock Span20 at (-200, 340, 0)
  stock Span21 at (-175, 340, 0)
  stock Span22 at (-150, 340, 0)
  stock Span23 at (-125, 340, 0)
  stock Span24 at (-100, 340, 0)
  stock Span25 at (-75, 340, 0)
  stock Span26 at (-50, 340, 0)
  stock Cap0 at (-700, 380, 0)
  stock Cap1 at (-675, 380, 0)
  stock Cap2 at (-650, 380, 0)
  stock Cap3 at (-625, 380, 0)
  stock Cap4 at (-600, 380, 0)
  stock Cap5 at (-575, 380, 0)
  stock Cap6 at (-550, 380, 0)
  stock Cap7 at (-525, 380, 0)
  stock Cap8 at (-500, 380, 0)
  stock Cap9 at (-475, 380, 0)
  stock Cap10 at (-450, 380, 0)
  stock Cap11 at (-425, 380, 0)
  stock Cap12 at (-400, 380, 0)
  stock Cap13 at (-375, 380, 0)
  stock Cap14 at (-350, 380, 0)
  stock Cap15 at (-325, 380, 0)
  stock Cap16 at (-300, 380, 0)
  stock Cap17 at (-275, 380, 0)
  stock Cap18 at (-250, 380, 0)
  stock Cap19 at (-225, 380, 0)
  stock Cap20 at (-200, 380, 0)
  stock Cap21 at (-175, 380, 0)
  stock Cap22 at (-150, 380, 0)
  stock Cap23 at (-125, 380, 0)
  stock Cap24 at (-100, 380, 0)
  stock Cap25 at (-75, 380, 0)
  stock Cap26 at (-50, 380, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Piers on Cell {
  AP0 {
    pick Pier0
    place Pier0 on Table at (-350, -200, 0)
  }

  AP1 {
    pick Pier1
    place Pier1 on Table at (-325, -200, 0)
  }

  AP2 {
    pick Pier2
    place Pier2 on Table at (-300, -200, 0)
  }

  AP3 {
    pick Pier3
    place Pier3 on Table at (-275, -200, 0)
  }

  AP4 {
    pick Pier4
    place Pier4 on Table at (-250, -200, 0)
  }

  AP5 {
    pick Pier5
    place Pier5 on Table at (-225, -200, 0)
  }

  AP6 {
    pick Pier6
    place Pier6 on Table at (-200, -200, 0)
  }

  AP7 {
    pick Pier7
    place Pier7 on Table at (-175, -200, 0)
  }

  AP8 {
    pick Pier8
    place Pier8 on Table at (-150, -200, 0)
  }

  AP9 {
    pick Pier9
    place Pier9 on Table at (-125, -200, 0)
  }

  AP10 {
    pick Pier10
    place Pier10 on Table at (-100, -200, 0)
  }

  AP11 {
    pick Pier11
    place Pier11 on Table at (-75, -200, 0)
  }

  AP12 {
    pick Pier12
    place Pier12 on Table at (-50, -200, 0)
  }

  AP13 {
    pick Pier13
    place Pier13 on Table at (-25, -200, 0)
  }

  AP14 {
    pick Pier14
    place Pier14 on Table at (0, -200, 0)
  }

  AP15 {
    pick Pier15
    place Pier15 on Table at (25, -200, 0)
  }

  AP16 {
    pick Pier16
    place Pier16 on Table at (50, -200, 0)
  }

  AP17 {
    pick Pier17
    place Pier17 on Table at (75, -200, 0)
  }

  AP18 {
    pick Pier18
    place Pier18 on Table at (100, -200, 0)
  }

  AP19 {
    pick Pier19
    place Pier19 on Table at (125, -200, 0)
  }

  AP20 {
    pick Pier20
    place Pier20 on Table at (150, -200, 0)
  }

  AP21 {
    pick Pier21
    place Pier21 on Table at (175, -200, 0)
  }

  AP22 {
    pick Pier22
    place Pier22 on Table at (200, -200, 0)
  }

  AP23 {
    pick Pier23
    place Pier23 on Table at (225, -200, 0)
  }

  AP24 {
    pick Pier24
    place Pier24 on Table at (250, -200, 0)
  }

  AP25 {
    pick Pier25
    place Pier25 on Table at (275, -200, 0)
  }

  AP26 {
    pick Pier26
    place Pier26 on Table at (300, -200, 0)
  }

  AS0 {
    pick Span0
    place Span0 on Pier0 at (-360, -195, 10)
  }

  AS1 {
    pick Span1
    place Span1 on Pier0, Pier1 at (-335, -195, 10)
  }

  AS2 {
    pick Span2
    place Span2 on Pier1, Pier2 at (-310, -195, 10)
  }

  AS3 {
    pick Span3
    place Span3 on Pier2, Pier3 at (-285, -195, 10)
  }

  AS4 {
    pick Span4
    place Span4 on Pier3, Pier4 at (-260, -195, 10)
  }

  AS5 {
    pick Span5
    place Span5 on Pier4, Pier5 at (-235, -195, 10)
  }

  AS6 {
    pick Span6
    place Span6 on Pier5, Pier6 at (-210, -195, 10)
  }

  AS7 {
    pick Span7
    place Span7 on Pier6, Pier7 at (-185, -195, 10)
  }

  AS8 {
    pick Span8
    place Span8 on Pier7, Pier8 at (-160, -195, 10)
  }

  AS9 {
    pick Span9
    place Span9 on Pier8, Pier9 at (-135, -195, 10)
  }

  AS10 {
    pick Span10
    place Span10 on Pier9, Pier10 at (-110, -195, 10)
  }

  AS11 {
    pick Span11
    place Span11 on Pier10, Pier11 at (-85, -195, 10)
  }

  AS12 {
    pick Span12
    place Span12 on Pier11, Pier12 at (-60, -195, 10)
  }

  AS13 {
    pick Span13
    place Span13 on Pier12, Pier13 at (-35, -195, 10)
  }

  AS14 {
    pick Span14
    place Span14 on Pier13, Pier14 at (-10, -195, 10)
  }

  AS15 {
    pick Span15
    place Span15 on Pier14, Pier15 at (15, -195, 10)
  }

  AS16 {
    pick Span16
    place Span16 on Pier15, Pier16 at (40, -195, 10)
  }

  AS17 {
    pick Span17
    place Span17 on Pier16, Pier17 at (65, -195, 10)
  }

  AS18 {
    pick Span18
    place Span18 on Pier17, Pier18 at (90, -195, 10)
  }

  AS19 {
    pick Span19
    place Span19 on Pier18, Pier19 at (115, -195, 10)
  }

  AS20 {
    pick Span20
    place Span20 on Pier19, Pier20 at (140, -195, 10)
  }

  AS21 {
    pick Span21
    place Span21 on Pier20, Pier21 at (165, -195, 10)
  }

  AS22 {
    pick Span22
    place Span22 on Pier21, Pier22 at (190, -195, 10)
  }

  AS23 {
    pick Span23
    place Span23 on Pier22, Pier23 at (215, -195, 10)
  }

  AS24 {
    pick Span24
    place Span24 on Pier23, Pier24 at (240, -195, 10)
  }

  AS25 {
    pick Span25
    place Span25 on Pier24, Pier25 at (265, -195, 10)
  }

  AS26 {
    pick Span26
    place Span26 on Pier25, Pier26 at (290, -195, 10)
  }

  AC0 {
    pick Cap0
    place Cap0 on Span0 at (-355, -193, 20)
  }

  AC1 {
    pick Cap1
    place Cap1 on Span1 at (-330, -193, 20)
  }

  AC2 {
    pick Cap2
    place Cap2 on Span2 at (-305, -193, 20)
  }

  AC3 {
    pick Cap3
    place Cap3 on Span3 at (-280, -193, 20)
  }

  AC4 {
    pick Cap4
    place Cap4 on Span4 at (-255, -193, 20)
  }

  AC5 {
    pick Cap5
    place Cap5 on Span5 at (-230, -193, 20)
  }

  AC6 {
    pick Cap6
    place Cap6 on Span6 at (-205, -193, 20)
  }

  AC7 {
    pick Cap7
    place Cap7 on Span7 at (-180, -193, 20)
  }

  AC8 {
    pick Cap8
    place Cap8 on Span8 at (-155, -193, 20)
  }

  AC9 {
    pick Cap9
    place Cap9 on Span9 at (-130, -193, 20)
  }

  AC10 {
    pick Cap10
    place Cap10 on Span10 at (-105, -193, 20)
  }

  AC11 {
    pick Cap11
    place Cap11 on Span11 at (-80, -193, 20)
  }

  AC12 {
    pick Cap12
    place Cap12 on Span12 at (-55, -193, 20)
  }

  AC13 {
    pick Cap13
    place Cap13 on Span13 at (-30, -193, 20)
  }

  AC14 {
    pick Cap14
    place Cap14 on Span14 at (-5, -193, 20)
  }

  AC15 {
    pick Cap15
    place Cap15 on Span15 at (20, -193, 20)
  }

  AC16 {
    pick Cap16
    place Cap16 on Span16 at (45, -193, 20)
  }

  AC17 {
    pick Cap17
    place Cap17 on Span17 at (70, -193, 20)
  }

  AC18 {
    pick Cap18
    place Cap18 on Span18 at (95, -193, 20)
  }

  AC19 {
    pick Cap19
    place Cap19 on Span19 at (120, -193, 20)
  }

  AC20 {
    pick Cap20
    place Cap20 on Span20 at (145, -193, 20)
  }

  AC21 {
    pick Cap21
    place Cap21 on Span21 at (170, -193, 20)
  }

  AC22 {
    pick Cap22
    place Cap22 on Span22 at (195, -193, 20)
  }

  AC23 {
    pick Cap23
    place Cap23 on Span23 at (220, -193, 20)
  }

  AC24 {
    pick Cap24
    place Cap24 on Span24 at (245, -193, 20)
  }

  AC25 {
    pick Cap25
    place Cap25 on Span25 at (270, -193, 20)
  }

  AC26 {
    pick Cap26
    place Cap26 on Span26 at (295, -193, 20)
  }
}
