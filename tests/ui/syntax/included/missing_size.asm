// A part whose box is one size short.
part Q = box(40, 40,)
