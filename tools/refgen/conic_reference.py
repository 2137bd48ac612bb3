# Independent reference values for tests/unit/orbit/conic_examples_test.cpp (python3 + mpmath, 40
# digits): Vallado's RV2COE (acos with quadrant checks on the eccentricity vector), Curtis's COE2RV
# (perifocal frame, 3-1-3 rotation), times by quadrature of dt = r^2/h dtheta, the asymptote as
# cos(theta_max) e_hat + sin(theta_max) h_hat x e_hat. Run: python3 conic_reference.py
from mpmath import mp, mpf, sqrt, acos, pi, cos, sin, atan2, quad, nstr
mp.dps = 40
def cross(a,b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def dot(a,b): return sum(x*y for x,y in zip(a,b))
def norm(a): return sqrt(dot(a,a))
def rv2coe(r, v, mu):
    r=[mpf(x) for x in r]; v=[mpf(x) for x in v]; mu=mpf(mu)
    h = cross(r,v); hm = norm(h); n = [-h[1], h[0], 0]; nm = norm(n)
    rm = norm(r); vm = norm(v)
    ev = [((vm**2 - mu/rm)*r[i] - dot(r,v)*v[i])/mu for i in range(3)]; e = norm(ev)
    xi = vm**2/2 - mu/rm; a = -mu/(2*xi); p = hm**2/mu
    inc = acos(h[2]/hm)
    Om = acos(n[0]/nm);  Om = 2*pi-Om if n[1] < 0 else Om
    w = acos(dot(n,ev)/(nm*e)); w = 2*pi-w if ev[2] < 0 else w
    nu = acos(dot(ev,r)/(e*rm)); nu = 2*pi-nu if dot(r,v) < 0 else nu
    u = acos(dot(n,r)/(nm*rm)); u = 2*pi-u if r[2] < 0 else u
    nus = nu if nu <= pi else nu - 2*pi
    tsp = quad(lambda t: (p/(1+e*cos(t)))**2/hm, [0, nus])   # time from perigee, by quadrature
    eh = [x/e for x in ev]; hh = [x/hm for x in h]; q = cross(hh, eh)
    out = dict(energy=xi, a=a, h=hm, p=p, e=e, i=inc, RAAN=Om, argp=w, nu=nu, u=u, tsp=tsp,
               rp=p/(1+e), up=eh)
    if e < 1:
        out.update(P=2*pi*sqrt(a**3/mu), ra=p/(1-e), vp=hm/(p/(1+e)), va=hm/(p/(1-e)))
    else:
        thmax = acos(-1/e)
        uinf = [cos(thmax)*eh[k] + sin(thmax)*q[k] for k in range(3)]
        # velocity direction far out: theta = theta_max - 1e-25
        th = thmax - mpf('1e-25')
        vfar = [mu/hm*(-sin(th)*eh[k] + (e+cos(th))*q[k]) for k in range(3)]
        vfar = [x/norm(vfar) for x in vfar]
        out.update(vinf=sqrt(2*xi), thmax=thmax, uinf=uinf, vfar=vfar,
                   dec=atan2(uinf[2], sqrt(uinf[0]**2+uinf[1]**2)), ra_asym=atan2(uinf[1],uinf[0]) % (2*pi))
    return out

def coe2rv(p, e, i, Om, w, nu, mu):
    p,e,i,Om,w,nu,mu = map(mpf,(p,e,i,Om,w,nu,mu))
    h = sqrt(mu*p)
    rp = [h**2/mu/(1+e*cos(nu))*cos(nu), h**2/mu/(1+e*cos(nu))*sin(nu), 0]
    vp = [-mu/h*sin(nu), mu/h*(e+cos(nu)), 0]
    R3 = lambda a: [[cos(a), -sin(a), 0],[sin(a), cos(a),0],[0,0,1]]
    R1 = lambda a: [[1,0,0],[0,cos(a),-sin(a)],[0,sin(a),cos(a)]]
    mm = lambda A,B: [[sum(A[r][k]*B[k][c] for k in range(3)) for c in range(3)] for r in range(3)]
    mv = lambda A,x: [sum(A[r][k]*x[k] for k in range(3)) for r in range(3)]
    Q = mm(mm(R3(Om), R1(i)), R3(w))
    return mv(Q, rp), mv(Q, vp)

def show(name, d):
    print("==", name)
    for k,v in d.items():
        if isinstance(v, list): print(" ", k, ", ".join(nstr(x, 20) for x in v))
        else: print(" ", k, nstr(v, 20))

show("Vallado 2-5 (SI)", rv2coe([6524834, 6862875, 6448296],[4901.327, 5533.756, -1976.341], mpf('398600.4418e9')))
show("Curtis 4.3 (SI)", rv2coe([-6045e3, -3490e3, 2500e3],[-3457, 6618, 2533], mpf('398600e9')))
d = pi/180; mu = mpf('398600e9'); h = mpf('80000e6')
r, v = coe2rv(h**2/mu, mpf('1.4'), 30*d, 40*d, 60*d, 30*d, mu)
print("== Curtis 4.7 state (SI)"); print("  r", ", ".join(nstr(x,20) for x in r)); print("  v", ", ".join(nstr(x,20) for x in v))
show("Curtis 4.7 elements", rv2coe(r, v, mu))
