"""The shape generators, one function per kind, with the keys of a case's [[shape]] table
(README, "[[shape]]"): lengths in the case's unit, each shape in its principal frame.

    rdem.shapes.hexapod(alpha=3, d=1)        # three orthogonal arms, tip to tip alpha d
    rdem.shapes.sphere(radius=0.5)
    rdem.shapes.obj("grain.obj", radius=0.05)
"""
from ._rdem import make_shape, read_shape_library


def sphere(radius=0.0, d=0.0, name=""):
    return make_shape("sphere", radius=radius, d=d, name=name)


def spherocylinder(alpha=0.0, d=0.0, L=0.0, name=""):
    return make_shape("spherocylinder", alpha=alpha, d=d, L=L, name=name)


def hexapod(alpha=0.0, d=0.0, L=0.0, name=""):
    return make_shape("hexapod", alpha=alpha, d=d, L=L, name=name)


def pentagon(alpha=0.0, d=0.0, L=0.0, name=""):
    return make_shape("pentagon", alpha=alpha, d=d, L=L, name=name)


def box(size, radius=0.0, d=0.0, name=""):
    return make_shape("box", size=tuple(size), radius=radius, d=d, name=name)


def _platonic(kind):
    def make(edge, radius=0.0, d=0.0, name=""):
        return make_shape(kind, edge=edge, radius=radius, d=d, name=name)
    make.__name__ = kind
    make.__doc__ = f"A rounded {kind} of core edge `edge` and rounding radius `radius` (or d = 2 radius)."
    return make


tetrahedron = _platonic("tetrahedron")
cube = _platonic("cube")
octahedron = _platonic("octahedron")
dodecahedron = _platonic("dodecahedron")
icosahedron = _platonic("icosahedron")


def obj(file, radius=0.0, d=0.0, scale=1.0, name=""):
    """A polyhedron read from a Wavefront OBJ file, rounded by `radius`."""
    return make_shape("obj", file=str(file), radius=radius, d=d, scale=scale, name=name)


def stl(file, radius=0.0, d=0.0, scale=1.0, name=""):
    """A polyhedron read from an STL file (ASCII or binary), rounded by `radius`."""
    return make_shape("stl", file=str(file), radius=radius, d=d, scale=scale, name=name)


def shp(file, name):
    """The shape called `name` in a Rockable shape library (.shp), as a case's kind = "shp"."""
    return read_shape_library(str(file), name)
