// Sharp cone of half-angle `cone` (deg), length L = 1, apex at the origin, axis +x, in the
// conical domain of cone3d.geo (wall, supersonic `inlet` on an outer cone of half-angle
// `outer` through the apex, supersonic `outlet` at x = L), meshed as a structured conical
// grid: the half y <= 0 (the plane y = 0, `symmetry`, holds the free stream at incidence in
// x-z). The meridian triangle is a transfinite grid of rays from the apex and stations along
// the wall and the outer line, about h apart (quadrilaterals, triangles at the apex); it is
// turned about the axis in two quarter turns of layers h apart on the wall at x = L. So the
// cells are hexahedra (prisms at the apex), and each level is the same grid with every
// spacing divided by sqrt(2): level n has h = h0 / 2^(n/2), cells x 2.83 a level.
If (!Exists(n)) n = 0; EndIf
If (!Exists(h0)) h0 = 0.02; EndIf
If (!Exists(cone)) cone = 10; EndIf
If (!Exists(outer)) outer = 30; EndIf
L = 1;
tc = cone * Pi / 180; to = outer * Pi / 180;
h = h0 / 2^(n / 2);
Point(1) = {0, 0, 0, h};
Point(2) = {L, 0, L * Tan(tc), h};
Point(3) = {L, 0, L * Tan(to), h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
nx = Round(L / h) + 1;
nr = Round(L * (Tan(to) - Tan(tc)) / h) + 1;
Transfinite Curve{1} = nx;
Transfinite Curve{3} = nx;
Transfinite Curve{2} = nr;
Transfinite Surface{1} = {1, 2, 3};
Recombine Surface{1};
nq = Round(0.5 * Pi * L * Tan(tc) / h);
s = 1; wall[] = {}; outlet[] = {}; inlet[] = {}; vol[] = {};
For k In {0:1}
  e[] = Extrude { {1, 0, 0}, {0, 0, 0}, Pi / 2 } { Surface{s}; Layers{nq}; Recombine; };
  s = e[0]; vol += e[1]; wall += e[2]; outlet += e[3]; inlet += e[4];
EndFor
Physical Surface("symmetry") = {1, s};
Physical Surface("wall") = {wall[]};
Physical Surface("outlet") = {outlet[]};
Physical Surface("inlet") = {inlet[]};
Physical Volume("fluid") = {vol[]};
