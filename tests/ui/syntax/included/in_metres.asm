units m deg
part Q = box(0.04, 0.04, 0.02)
