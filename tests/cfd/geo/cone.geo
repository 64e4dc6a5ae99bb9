If (!Exists(h)) h = 0.02; EndIf
If (!Exists(cone)) cone = 10; EndIf
If (!Exists(outer)) outer = 32; EndIf
If (!Exists(xs)) xs = 0; EndIf
If (!Exists(sector)) sector = 2; EndIf  // the slice's angle, degrees
tc = cone * Pi / 180; to = outer * Pi / 180; L = 1; dphi = sector * Pi / 180;
Point(1) = {xs, xs * Tan(tc), 0, h};
Point(2) = {L, L * Tan(tc), 0, h};
Point(3) = {L, L * Tan(to), 0, h};
Point(4) = {xs, xs * Tan(to), 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};
If (xs > 0) Line(4) = {4, 1}; Curve Loop(1) = {1, 2, 3, 4}; EndIf
If (xs <= 0) Curve Loop(1) = {1, 2, 3}; EndIf
Plane Surface(1) = {1};
// structured = 1 (apex at the origin only): a conical grid, nested when h halves. Rays from the
// apex (the triangle's collapsed side) at equal angles, about h apart at x = L, and stations
// along the wall and the outer line h apart; quadrilaterals (triangles at the apex), so the
// slab is hexahedra and, at the apex, prisms.
If (!Exists(structured)) structured = 0; EndIf
If (structured == 1 && xs <= 0)
  nx = Round(L / h) + 1;
  nr = Round(L * (Tan(to) - Tan(tc)) / h) + 1;
  Transfinite Curve{1} = nx;
  Transfinite Curve{3} = nx;
  Transfinite Curve{2} = nr;
  Transfinite Surface{1} = {1, 2, 3};
  Recombine Surface{1};
EndIf
ext[] = Extrude { {1, 0, 0}, {0, 0, 0}, dphi } { Surface{1}; Layers{1}; Recombine; };
Physical Surface("symmetry") = {1, ext[0]};
Physical Surface("wall") = {ext[2]};
Physical Surface("outlet") = {ext[3]};
Physical Surface("inlet") = {ext[4]};
If (xs > 0) Physical Surface("inlet_tip") = {ext[5]}; EndIf
Physical Volume("fluid") = {ext[1]};
