#!/usr/bin/env python3
"""A probe of issue 15's planar-quad target (eighth session; research, not part of the product
or its tests): a Gauss-Newton / trust-region least-squares solve (scipy's `least_squares`
with a sparse Jacobian) of the patch's M1 grid for planar quads, each node free to slide on
the exact parametric surface (u, v) and to leave it along the normal (h), the boundary nodes
held on their sides, against regularity (equal diagonals and sides per quad), the lines'
tangential fairness and the offsets. It answers whether the Jacobi projection solver of
`crates/springgrid-planar` merely converges too slowly or the target itself is out of reach.

Usage (needs numpy and scipy, e.g. `python3 -m venv v && v/bin/pip install numpy scipy`):

    springgrid generate --example patch --edge-length 2.5 --pattern m1 --out out/p -q
    python3 docs/planar_lm_probe.py out/p/grid.json W_PLANE[,W_PLANE...] W_REG W_OFFSET [W_FAIR]

W_PLANE is a comma-separated continuation of planarity weights; the offset weight is per
0.1 m. Prints planarity, q (Eq. 22), mean fluency and the largest offset and slide.
The patch's surface is written out below (Example::Patch in crates/springgrid/src/examples.rs);
the grid is read as the 25-column node matrix of the patch at 2.5 m.
"""
import json
import sys

import numpy as np
from scipy.optimize import least_squares
from scipy.sparse import lil_matrix
PI=np.pi
def S(u,v):
    s,t=2*u-1,2*v-1
    x=30*s+2.5*np.sin(PI*v)*(1-0.3*s); y=20*t+1.8*np.sin(PI*u)
    z=9*(1-0.75*s*s)*(1-0.55*t*t)+2.5*s*t-np.sin(PI*u)*t
    return np.stack([x,y,z],-1)
def frame(u,v,e=1e-6):
    Su=(S(u+e,v)-S(u-e,v))/(2*e); Sv=(S(u,v+e)-S(u,v-e))/(2*e)
    n=np.cross(Su,Sv); n/=np.linalg.norm(n,axis=-1)[...,None]; return n
g=json.load(open(sys.argv[1])); X0=np.array(g['nodes']); F=np.array(g['faces'])
wps=[float(x) for x in sys.argv[2].split(',')]; wp=wps[0]; wr=float(sys.argv[3]); wh=float(sys.argv[4]); wf=float(sys.argv[5]) if len(sys.argv)>5 else 0
n=len(X0); C=25; R=n//C
# invert S for (u,v)
U=(X0[:,0]+30)/60; V=(X0[:,1]+20)/40
for it in range(30):
    P=S(U,V); e=1e-6
    Su=(S(U+e,V)-S(U-e,V))/(2*e); Sv=(S(U,V+e)-S(U,V-e))/(2*e)
    r=X0-P
    # solve 2x2 normal eq
    a=(Su*Su).sum(1); b=(Su*Sv).sum(1); c=(Sv*Sv).sum(1); p=(Su*r).sum(1); q=(Sv*r).sum(1)
    det=a*c-b*b; U+= (c*p-b*q)/det; V+=(a*q-b*p)/det
print('inversion err', np.abs(S(U,V)-X0).max())
row=np.arange(n)//C; col=np.arange(n)%C
fixu=(col==0)|(col==C-1); fixv=(row==0)|(row==R-1)
# variable layout: u (if free), v (if free), h (all)
iu=-np.ones(n,int); iv=-np.ones(n,int); ih=-np.ones(n,int); k=0
for i in range(n):
    if not fixu[i]: iu[i]=k; k+=1
    if not fixv[i]: iv[i]=k; k+=1
    ih[i]=k; k+=1
nv=k
def unpack(z):
    u=U.copy(); v=V.copy(); h=z[ih]
    u[~fixu]=z[iu[~fixu]]; v[~fixv]=z[iv[~fixv]]
    return u,v,h
def pos(z):
    u,v,h=unpack(z); return S(u,v)+h[:,None]*frame(u,v), h
z0=np.zeros(nv); z0[iu[~fixu]]=U[~fixu]; z0[iv[~fixv]]=V[~fixv]
L0=np.mean([np.linalg.norm(X0[q[0]]-X0[q[1]]) for q in F])
# lines: rows and columns triples for fairness
trip=[]
for rr in range(R):
    for cc in range(1,C-1): trip.append((rr*C+cc-1, rr*C+cc, rr*C+cc+1))
for cc in range(C):
    for rr in range(1,R-1): trip.append(((rr-1)*C+cc, rr*C+cc, (rr+1)*C+cc))
trip=np.array(trip)
def planarity(X):
    a,b,c,d=[X[F[:,k]] for k in range(4)]
    m=np.cross(c-a,d-b); m/=np.linalg.norm(m,axis=1)[:,None]
    L=0.5*(np.linalg.norm(c-a,axis=1)+np.linalg.norm(d-b,axis=1))
    return ((m*(a-b+c-d)).sum(1)/2)/L
def res(z):
    X,h=pos(z)
    a,b,c,d=[X[F[:,k]] for k in range(4)]
    r1=wp*planarity(X)
    l=lambda p,q: np.linalg.norm(p-q,axis=1)
    r2=wr*np.concatenate([(l(a,c)-l(b,d))/L0, (l(a,b)-l(b,c))/L0, (l(b,c)-l(c,d))/L0, (l(c,d)-l(d,a))/L0])
    r3=wh*h/0.1
    out=[r1,r2,r3]
    if wf>0:
        u_,v_,_=unpack(z); N=frame(u_,v_)[trip[:,1]]
        d2=(X[trip[:,0]]-2*X[trip[:,1]]+X[trip[:,2]])/L0
        d2=d2-N*(N*d2).sum(1)[:,None]
        out.append(wf*d2.ravel())
    return np.concatenate(out)
# sparsity
m0=len(res(z0)); Sp=lil_matrix((m0,nv),dtype=int)
def vars_of(i): return [j for j in (iu[i],iv[i],ih[i]) if j>=0]
rowk=0
nq=len(F)
for qi,q in enumerate(F):
    for i in q:
        for j in vars_of(i): Sp[qi,j]=1
for blk in range(4):
    for qi,q in enumerate(F):
        for i in q:
            for j in vars_of(i): Sp[nq+blk*nq+qi,j]=1
base=5*nq
for i in range(n): Sp[base+i, ih[i]]=1
if wf>0:
    base+=n
    for t,(a_,b_,c_) in enumerate(trip):
        for comp in range(3):
            for i in (a_,b_,c_):
                for j in vars_of(i): Sp[base+3*t+comp,j]=1
zz=z0
for wp in wps:
    sol=least_squares(res,zz,jac_sparsity=Sp.tocsr(),method='trf',x_scale='jac',max_nfev=200,xtol=1e-12,ftol=1e-12)
    zz=sol.x
    X_,h_=pos(zz); pp=np.abs(planarity(X_)); print(' wp',wp,'max %.3f%% mean %.3f%% |h| %.3f'%(100*pp.max(),100*pp.mean(),abs(h_).max()))
X,h=pos(sol.x)
def qquad(X):
    a,b,c,d=[X[F[:,k]] for k in range(4)]
    A=lambda p,q,r: 0.5*np.linalg.norm(np.cross(q-p,r-p),axis=1)
    l2=lambda p,q: ((p-q)**2).sum(1)
    t1=(A(a,b,c)*A(b,c,d)/((l2(a,b)+l2(a,d))*(l2(a,b)+l2(b,c))))**0.25
    t2=(A(c,d,a)*A(a,b,d)/((l2(b,c)+l2(c,d))*(l2(c,d)+l2(a,d))))**0.25
    return 4*t1*t2
def fluency(X):
    d1=X[trip[:,1]]-X[trip[:,0]]; d2=X[trip[:,2]]-X[trip[:,1]]
    c=(d1*d2).sum(1)/np.linalg.norm(d1,axis=1)/np.linalg.norm(d2,axis=1)
    return np.degrees(np.arccos(np.clip(c,-1,1)))
p0=np.abs(planarity(X0)); p=np.abs(planarity(X))
print('status',sol.status,'nfev',sol.nfev)
print('before: plan mean %.3f%% max %.3f%% q %.4f min %.3f flu %.2f'%(100*p0.mean(),100*p0.max(),qquad(X0).mean(),qquad(X0).min(),fluency(X0).mean()))
print('after : plan mean %.3f%% max %.3f%% q %.4f min %.3f flu %.2f  |h| max %.3f mean %.3f  max slide %.2f'%(100*p.mean(),100*p.max(),qquad(X).mean(),qquad(X).min(),fluency(X).mean(),abs(h).max(),abs(h).mean(), np.linalg.norm(X-X0,axis=1).max()))
np.save('/tmp/proto/X.npy',X)
