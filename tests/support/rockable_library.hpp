// Hand-written Rockable shape library shared by the Rockable tests: a rod (segment of
// length 0.2, R = 0.05), a ball (R = 0.1) and a ground plate (the y = 0 plane, R = 0.01),
// in their principal frames (preCompDone y).
#pragma once

namespace rdem::support {

inline constexpr const char* kRockableLibrary = R"(<
name Rod
radius 0.05
preCompDone y
volume 0.0020943951023931952
I/m 0.001 0.0052 0.0052
nv 2
-0.1 0 0
0.1 0 0
ne 1
0 1
nf 0
>
<
name Ball
radius 0.1
preCompDone y
volume 0.004188790204786391
I/m 0.004 0.004 0.004
nv 1
0 0 0
ne 0
nf 0
>
<
name Ground
radius 0.01
preCompDone y
volume 1
I/m 1 1 1
nv 4
-2 0 -2
2 0 -2
2 0 2
-2 0 2
ne 4
0 1
1 2
2 3
3 0
nf 1
4 0 1 2 3
>
)";

}  // namespace rdem::support
