#!/usr/bin/env python3
"""High-degree and large B-spline faces: `brepscope info` CPU time on a 100 x 100 x 10 mm box
whose top face is one clamped B-spline surface of degree d with n x n poles (a gentle wave,
amplitude 3 mm), for each d and n asked for. Standard library only.

  bspline_faces.py --brepscope BIN [--degrees 3,7,15,31] [--poles 50,100,200,400,600]
                   [--cap CPU_S] [--keep DIR]

Each file is written to a temporary folder (or DIR) and read once, in its own process
under a CPU-time limit; a run past the cap is reported as such and the larger sizes of that
degree are skipped. Prints a Markdown table: CPU seconds, microseconds per pole, the area
read, and the growth exponent of time in the pole count between consecutive sizes.
"""

import argparse
import math
import os
import resource
import subprocess
import sys
import tempfile


def box_with_bspline_top(deg, n):
    """The STEP text of the box (see the module docstring)."""
    h=100.0/(n-1)
    L=[]; nid=[100]
    def new(text):
        nid[0]+=1; L.append(f"#{nid[0]}={text};"); return nid[0]
    def z(i,j): return 3.0*math.sin(i*h/15.0)*math.cos(j*h/20.0)
    pole={}
    for i in range(n):
        for j in range(n):
            pole[i,j]=new(f"CARTESIAN_POINT('',({i*h:.6f},{j*h:.6f},{z(i,j):.6f}))")
    nk=n-deg
    knots=",".join(f"{k}." for k in range(nk+1))
    mults=",".join([str(deg+1)]+["1"]*(nk-1)+[str(deg+1)])
    rows=",".join("("+",".join(f"#{pole[i,j]}" for j in range(n))+")" for i in range(n))
    surf=new(f"B_SPLINE_SURFACE_WITH_KNOTS('',{deg},{deg},({rows}),.UNSPECIFIED.,.F.,.F.,.F.,({mults}),({mults}),({knots}),({knots}),.UNSPECIFIED.)")
    corner={}
    for (i,j) in [(0,0),(n-1,0),(n-1,n-1),(0,n-1)]:
        corner[i,j]=new(f"VERTEX_POINT('',#{pole[i,j]})")
    def bcurve(ids):
        return new(f"B_SPLINE_CURVE_WITH_KNOTS('',{deg},("+",".join(f"#{x}" for x in ids)+f"),.UNSPECIFIED.,.F.,.F.,({mults}),({knots}),.UNSPECIFIED.)")
    c1=bcurve([pole[i,0] for i in range(n)])          # v=0, u increasing
    c2=bcurve([pole[n-1,j] for j in range(n)])        # u=1
    c3=bcurve([pole[i,n-1] for i in range(n)])        # v=1
    c4=bcurve([pole[0,j] for j in range(n)])          # u=0
    V={}
    for (i,j) in [(0,0),(n-1,0),(n-1,n-1),(0,n-1)]:
        V['T',i,j]=corner[i,j]
        p=new(f"CARTESIAN_POINT('',({i*h:.6f},{j*h:.6f},-10.))")
        V['B',i,j]=new(f"VERTEX_POINT('',#{p})")
        V['P',i,j]=p
    N=n-1
    def line(a,b,dx,dy,dz):
        d=new(f"DIRECTION('',({dx},{dy},{dz}))"); vec=new(f"VECTOR('',#{d},1.)")
        return new(f"LINE('',#{a},#{vec})")
    def edge(v1,v2,c): return new(f"EDGE_CURVE('',#{v1},#{v2},#{c},.T.)")
    e1=edge(V['T',0,0],V['T',N,0],c1); e2=edge(V['T',N,0],V['T',N,N],c2); e3=edge(V['T',0,N],V['T',N,N],c3); e4=edge(V['T',0,0],V['T',0,N],c4)
    b1=edge(V['B',0,0],V['B',N,0],line(V['P',0,0],0,1.,0.,0.)); b2=edge(V['B',N,0],V['B',N,N],line(V['P',N,0],0,0.,1.,0.))
    b3=edge(V['B',0,N],V['B',N,N],line(V['P',0,N],0,1.,0.,0.)); b4=edge(V['B',0,0],V['B',0,N],line(V['P',0,0],0,0.,1.,0.))
    s00=edge(V['B',0,0],V['T',0,0],line(V['P',0,0],0,0.,0.,1.)); s10=edge(V['B',N,0],V['T',N,0],line(V['P',N,0],0,0.,0.,1.))
    s11=edge(V['B',N,N],V['T',N,N],line(V['P',N,N],0,0.,0.,1.)); s01=edge(V['B',0,N],V['T',0,N],line(V['P',0,N],0,0.,0.,1.))
    def face(loop, surf):
        oe=[new(f"ORIENTED_EDGE('',*,*,#{e},{'.T.' if f else '.F.'})") for e,f in loop]
        l=new("EDGE_LOOP('',("+",".join(f"#{x}" for x in oe)+"))")
        b=new(f"FACE_OUTER_BOUND('',#{l},.T.)")
        return new(f"ADVANCED_FACE('',(#{b}),#{surf},.T.)")
    def plane(pt,nx,ny,nz,rx,ry,rz):
        d=new(f"DIRECTION('',({nx},{ny},{nz}))"); r=new(f"DIRECTION('',({rx},{ry},{rz}))")
        a=new(f"AXIS2_PLACEMENT_3D('',#{pt},#{d},#{r})"); return new(f"PLANE('',#{a})")
    fs=[face([(e1,1),(e2,1),(e3,0),(e4,0)],surf),
        face([(b4,1),(b3,1),(b2,0),(b1,0)],plane(V['P',0,0],0.,0.,-1.,1.,0.,0.)),
        face([(b1,1),(s10,1),(e1,0),(s00,0)],plane(V['P',0,0],0.,-1.,0.,1.,0.,0.)),
        face([(b2,1),(s11,1),(e2,0),(s10,0)],plane(V['P',N,0],1.,0.,0.,0.,1.,0.)),
        face([(b3,0),(s01,1),(e3,1),(s11,0)],plane(V['P',0,N],0.,1.,0.,1.,0.,0.)),
        face([(b4,0),(s00,1),(e4,1),(s01,0)],plane(V['P',0,0],-1.,0.,0.,0.,1.,0.))]
    sh=new("CLOSED_SHELL('',("+",".join(f"#{x}" for x in fs)+"))")
    sbsm=new(f"MANIFOLD_SOLID_BREP('',#{sh})")
    hdr="""ISO-10303-21;
    HEADER;
    FILE_DESCRIPTION(('bspline sheet'),'2;1');
    FILE_NAME('s.step','2026-01-01T00:00:00',(''),(''),'','','');
    FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));
    ENDSEC;
    DATA;
    #1=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.));
    #2=(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.));
    #3=(NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT());
    #4=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-06),#1,'distance_accuracy_value','');
    #5=(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#4)) GLOBAL_UNIT_ASSIGNED_CONTEXT((#1,#2,#3)) REPRESENTATION_CONTEXT('',''));
    """
    L.append(f"#{nid[0]+1}=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#{sbsm}),#5);")
    return hdr+"\n".join(L)+"\nENDSEC;\nEND-ISO-10303-21;\n"


def cpu_run(cmd, cap):
    """(exit code, CPU seconds of the child, stdout) with RLIMIT_CPU at cap."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)

    def limit():
        resource.setrlimit(resource.RLIMIT_CPU, (int(cap), int(cap) + 1))

    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                       preexec_fn=limit)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.returncode, cpu, p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--brepscope", required=True)
    ap.add_argument("--degrees", default="3,7,15,31")
    ap.add_argument("--poles", default="50,100,200,400,600")
    ap.add_argument("--cap", type=float, default=120.0)
    ap.add_argument("--keep")
    a = ap.parse_args()
    folder = a.keep or tempfile.mkdtemp(prefix="brepscope_bspline_")
    os.makedirs(folder, exist_ok=True)
    print("| degree | poles per side | file MB | CPU s | us per pole | area | exponent |")
    print("|---|---|---|---|---|---|---|")
    for d in (int(x) for x in a.degrees.split(",")):
        prev = None
        for n in (int(x) for x in a.poles.split(",")):
            if n <= d:
                continue
            path = os.path.join(folder, f"bspline_d{d}_n{n}.step")
            with open(path, "w") as f:
                f.write(box_with_bspline_top(d, n))
            mb = os.path.getsize(path) / 1e6
            rc, cpu, out = cpu_run([a.brepscope, "info", path], a.cap)
            if not a.keep:
                os.remove(path)
            if rc < 0 or cpu >= a.cap:
                print(f"| {d} | {n} | {mb:.1f} | over {a.cap:g} | | | |")
                break
            area = next((l.split("area")[1].split(",")[0].strip() for l in out.splitlines()
                         if l.strip().startswith("area")), "?")
            exp = ""
            if prev:
                exp = f"{math.log(cpu / prev[1]) / math.log((n * n) / (prev[0] ** 2)):.2f}"
            print(f"| {d} | {n} | {mb:.1f} | {cpu:.2f} | {1e6 * cpu / (n * n):.0f} | {area} "
                  f"| {exp} |", flush=True)
            prev = (n, cpu)


if __name__ == "__main__":
    sys.exit(main())
