// Parts that use the including file's constant, one misspelt.
part Q = box(pitch, pitch, 20)
part R = box(pich, pitch, 20)
