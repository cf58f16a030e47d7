#!/usr/bin/env python3
"""Evidence for one equivalent C++ mutant (docs/mutation_equivalent.toml): the last edge of the
velocity-peak search in online_reference.cpp's peaks(), 1.0 -> 1.5.

A line-by-line Python port of peaks(), within() and quintic_duration() (IEEE doubles, the same
operations in the same order) run with both edges on random quintics that end at rest, a third
of them built with the three roots of p'' at 1 and in (1, 1.5], and on random derived durations
from motion. Prints how many differ (0 expected). Run: python3 tests/mutation/peak_edge_check.py
"""

import math
import random
def coeffs(p0,V,A,goal):
    D=goal-p0-V-0.5*A; E=-V-A; F=-A
    return 10*D-4*E+0.5*F, -15*D+7*E-F, 6*D-3*E+0.5*F
class P:
    def __init__(s,V,A,c3,c4,c5): s.V,s.A,s.c3,s.c4,s.c5=V,A,c3,c4,c5
    def d1(s,u): return s.V+u*(s.A+u*(3*s.c3+u*(4*s.c4+u*5*s.c5)))
    def d2(s,u): return s.A+u*(6*s.c3+u*(12*s.c4+u*20*s.c5))
    def d3(s,u): return 6*s.c3+u*(24*s.c4+u*60*s.c5)
def roots(a,b,c):
    out=[]
    keep=lambda u: out.append(u) if 0<u<1 else None
    if a==0:
        if b!=0: keep(-c/b)
        return out
    disc=b*b-4*a*c
    if disc<0: return []
    r=math.sqrt(disc); q=-0.5*(b+math.copysign(r,b))
    u1=q/a; u2=c/q if q!=0 else u1
    if u1>u2: u1,u2=u2,u1
    keep(u1)
    if u2!=u1: keep(u2)
    return out
def peaks(p,last):
    crit=roots(60*p.c5,24*p.c4,6*p.c3)
    ap=max(abs(p.d2(0.)),abs(p.d2(1.))); vp=max(abs(p.d1(0.)),abs(p.d1(1.)))
    edges=[0.0]
    for c in crit: ap=max(ap,abs(p.d2(c))); edges.append(c)
    edges.append(last)
    for k in range(len(edges)-1):
        lo,hi=edges[k],edges[k+1]; flo=p.d2(lo)
        if (flo<0)==(p.d2(hi)<0): continue
        u=0.5*(lo+hi)
        for it in range(60):
            f=p.d2(u)
            if (f<0)==(flo<0): lo=u; flo=f
            else: hi=u
            d=p.d3(u)
            nxt=u-f/d if d!=0 else 0.5*(lo+hi)
            if not (nxt>lo and nxt<hi): nxt=0.5*(lo+hi)
            done=abs(nxt-u)<=1e-15
            u=nxt
            if done: break
        vp=max(vp,abs(p.d1(u)))
    return vp,ap
def within(p,T,vmax,amax,last):
    vp,ap=peaks(p,last); k=1+1e-9
    return vp/T<=vmax*k and ap/(T*T)<=amax*k
def qd(p0,v0,a0,goal,vmax,amax,last):
    d=abs(goal-p0)
    t_rest=max(0 if math.isinf(vmax) else 1.875*d/vmax, 0 if math.isinf(amax) else math.sqrt(5.773502691896258*d/amax))
    if v0==0 and a0==0: return t_rest,True
    t_stop=max(0 if math.isinf(amax) else abs(v0)/amax+abs(a0)/amax, 0 if math.isinf(vmax) else 2*abs(v0)/vmax)
    def feas(T):
        V=v0*T; A=a0*T*T; c3,c4,c5=coeffs(p0,V,A,goal); return within(P(V,A,c3,c4,c5),T,vmax,amax,last)
    lo=max(0.25*t_rest,0.25*t_stop,1e-3)
    if feas(lo): return lo,True
    hi=lo
    for k in range(60):
        hi=lo*1.25
        if feas(hi): break
        lo=hi
    if not feas(hi): return hi,False
    it=0
    while it<32 and hi-lo>1e-6*hi:
        mid=0.5*(lo+hi)
        if feas(mid): hi=mid
        else: lo=mid
        it+=1
    return hi,True


def from_pdd(k, r1, r2, r3):
    """The quintic ending at rest whose p'' is k (u - r1)(u - r2)(u - r3) (r1 = 1)."""
    e1, e2, e3 = r1 + r2 + r3, r1 * r2 + r1 * r3 + r2 * r3, r1 * r2 * r3
    A, c3, c4, c5 = -k * e3, k * e2 / 6, -k * e1 / 12, k / 20
    return P(-(A + 3 * c3 + 4 * c4 + 5 * c5), A, c3, c4, c5)


def main():
    rng = random.Random(2)
    diff = late = 0
    for i in range(300000):
        k = rng.choice([-1, 1]) * 10 ** rng.uniform(-3, 3)
        if i % 3 == 0:
            s = sorted([rng.uniform(1, 1.5), rng.uniform(1, 1.5)])
            p = from_pdd(k, 1.0, s[0], s[1])
        elif i % 3 == 1:
            p = from_pdd(k, 1.0, rng.uniform(-3, 1.0), rng.uniform(1.0, 3))
        else:
            V, A, D = (rng.uniform(-5, 5) * 10 ** rng.uniform(-3, 2) for _ in range(3))
            p = P(V, A, *coeffs(0.0, V, A, D))
        crit = roots(60 * p.c5, 24 * p.c4, 6 * p.c3)
        late += bool(crit and crit[-1] > 0.5)
        diff += peaks(p, 1.0)[0] != peaks(p, 1.5)[0]
    print(f"polynomials 300000 (last root of p''' > 0.5: {late}), vpeak differs: {diff}")
    d2 = n = 0
    while n < 20000:
        p0, goal, v0 = rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-2, 2)
        a0 = rng.uniform(-1, 1) * rng.choice([0, 1])
        vmax = rng.choice([math.inf, rng.uniform(0.1, 3)])
        amax = rng.choice([math.inf, rng.uniform(0.05, 2)])
        if math.isinf(vmax) and math.isinf(amax):
            continue
        n += 1
        d2 += qd(p0, v0, a0, goal, vmax, amax, 1.0) != qd(p0, v0, a0, goal, vmax, amax, 1.5)
    print(f"derived durations {n}, differ: {d2}")


if __name__ == "__main__":
    main()
