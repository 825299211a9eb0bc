// asmc check
units mm deg

// Each solid doubles the one before: S16 expands to 2^17 - 1 nodes.
solid S0 = box(10, 10, 10)
solid S1 = S0 & S0
solid S2 = S1 & S1
solid S3 = S2 & S2
solid S4 = S3 & S3
solid S5 = S4 & S4
solid S6 = S5 & S5
solid S7 = S6 & S6
solid S8 = S7 & S7
solid S9 = S8 & S8
solid S10 = S9 & S9
solid S11 = S10 & S10
solid S12 = S11 & S11
solid S13 = S12 & S12
solid S14 = S13 & S13
solid S15 = S14 & S14
solid S16 = S15 & S15
solid S17 = S16 & S16

part P = S17
