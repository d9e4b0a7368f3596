# Closed-form E/E_c and nu of the bulk bonded BCC lattice along a cube axis (docs/calibration.md §1.2).
# Run: python3 docs/calibration/bcc_bulk.py
# Affine elasticity of the bonded BCC lattice along a cube axis (per unit R E_c), unconfined:
import math
Kn_c, Ks_c = 5.2, 2.0            # contact (series of two particles): k_n = 2.6*2*D*Ec/2 = 5.2 R Ec, k_s = 2 R Ec
Kn_b, Ks_b = 1.3*math.pi, 0.5*math.pi   # bond: kbar*A = 2.6 Ec/(2R) * pi R^2, Ec/(2R) * pi R^2
mu = 0.5
c = 4.0 / (32.0/(3*math.sqrt(3)))  # 4 R^2 / V_p, V_p = a^3/2 (per R)
def elastic(Ks):
    Kn = Kn_c + Kn_b
    C11 = c*((4/9)*(Kn-Ks) + (4/3)*Ks); C12 = c*(4/9)*(Kn-Ks)
    return (C11-C12)*(C11+2*C12)/(C11+C12), C12/(C11+C12)
E, nu = elastic(Ks_c + Ks_b); print("no sliding: E/Ec %.4f nu %.4f" % (E, nu))
nu = 0.3
for it in range(50):
    ratio = math.sqrt(2)*(1+nu)/(1-2*nu)         # |u_t|/|u_n| for uniaxial stress along [001]
    Ks = Ks_b + (min(Ks_c, mu*Kn_c/ratio))        # sliding caps the contact shear at mu F_n
    E, nu = elastic(Ks)
print("sliding contacts: E/Ec %.4f nu %.4f (|u_t|/|u_n| = %.2f, contact F_s/F_n if elastic = %.2f)" % (E, nu, ratio, ratio*Ks_c/Kn_c))
