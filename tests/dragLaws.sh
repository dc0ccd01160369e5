#!/bin/bash
# The coupling's drag laws against their published formulas, one sphere at a
# time (dragLawValue prints the coefficient beta [kg/s] of F = beta (U - u_p),
# the Model A drag). The reference values are computed here, by hand, from
# the papers' equations; the limits are physics the laws must obey:
#   - Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53:489, eq. (9),
#     at (eps, Re) = (0.4, 10) and (0.7, 100): relative 1e-9;
#   - Koch & Hill (2001) as fitted by Benyahia et al. (2006), Powder
#     Technol. 162:166, both branches (phi 0.6 and 0.2): relative 1e-9;
#   - a packed bed at Re -> 0 (eps 0.4): Beetstra and Koch-Hill within 2 %
#     of Carman-Kozeny (dP/L = 180 mu phi^2 U_s/(eps^3 d^2), the Model A
#     share eps of it per particle), Gidaspow (Ergun, 150) within 1e-6 of
#     Ergun's own viscous term;
#   - a single sphere at Re -> 0 (eps = 1): Beetstra, Koch-Hill, Gidaspow
#     (Wen & Yu) and Schiller-Naumann within 1 % of Stokes 3 pi mu d;
#   - an unknown law is refused with the valid ones listed.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

fails=0
value() {  # value law d eps ur rho mu
    dragLawValue -law "$1" -d "$2" -eps "$3" -ur "$4" -rho "$5" -mu "$6" 2>&1 \
        | awk '/^beta /{print $2}'
}
compare() {  # compare name got expected reltol
    if /usr/bin/python3 -c "import sys; g, e, t = map(float, sys.argv[1:4]); sys.exit(0 if abs(g - e) <= t * abs(e) else 1)" "$2" "$3" "$4" 2>/dev/null; then
        echo "PASS $1: $2 (reference $3, tolerance $4)"
    else
        echo "FAIL $1: $2 (reference $3, tolerance $4)"; fails=$((fails + 1))
    fi
}

D=1e-3 RHO=1000 MU=2e-3
ref() {  # ref python-expression-of(d, eps, ur, rho, mu) d eps ur rho mu
    /usr/bin/python3 - "$@" <<'EOF'
import math, sys
d, eps, ur, rho, mu = map(float, sys.argv[2:7])
phi = 1 - eps
stokes = 3 * math.pi * mu * d
def beetstra():
    # Beetstra et al. (2007) eq. (9): F_d = 3 pi mu d (eps ur) F
    Re = eps * rho * ur * d / mu
    F0 = 10 * phi / eps**2 + eps**2 * (1 + 1.5 * math.sqrt(phi))
    F1 = (0.413 * Re / (24 * eps**2) * (1 / eps + 3 * phi * eps + 8.4 * Re**-0.343)
          / (1 + 10**(3 * phi) * Re**(-(1 + 4 * phi) / 2)))
    return stokes * eps * (F0 + F1)
def kochhill():
    # Benyahia et al. (2006): beta_V = 18 mu eps^2 phi F/d^2, per particle
    # beta_V V_p/phi; F = F0 + F3 Re/2, Re = eps rho ur d/(2 mu)
    Re = eps * rho * ur * d / (2 * mu)
    if phi < 0.4:
        F0 = ((1 + 3 * math.sqrt(phi / 2) + 135 / 64 * phi * math.log(phi) + 16.14 * phi)
              / (1 + 0.681 * phi - 8.48 * phi**2 + 8.16 * phi**3))
    else:
        F0 = 10 * phi / eps**3
    F3 = 0.0673 + 0.212 * phi + 0.0232 / eps**5
    betaV = 18 * mu * eps**2 * phi * (F0 + 0.5 * F3 * Re) / d**2
    return betaV * math.pi / 6 * d**3 / phi
def carman():
    # Carman-Kozeny packed bed: the Model A drag per particle is eps times
    # the bed's pressure gradient per particle, U_s = eps ur
    return eps * 180 * mu * phi**2 * eps * ur / (eps**3 * d**2) * math.pi / 6 * d**3 / phi / ur
def ergunViscous():
    # Ergun (1952) viscous term, Gidaspow's per-particle form beta_V V_p/phi
    return 150 * phi**2 * mu / (eps * d**2) * math.pi / 6 * d**3 / phi
print("%.17g" % eval(sys.argv[1]))
EOF
}

# --- the formulas
for args in "0.4 0.05" "0.7 0.2857142857142857"; do      # Re = 10 and 100
    set -- $args
    compare "Beetstra eps $1, Re $(/usr/bin/python3 -c "print(round($1*$RHO*$2*$D/$MU))")" \
        "$(value Beetstra $D $1 $2 $RHO $MU)" "$(ref 'beetstra()' $D $1 $2 $RHO $MU)" 1e-9
done
for args in "0.4 0.05" "0.8 0.1"; do
    set -- $args
    compare "KochHill eps $1 (phi $(/usr/bin/python3 -c "print(round(1-$1, 3))"))" \
        "$(value KochHill $D $1 $2 $RHO $MU)" "$(ref 'kochhill()' $D $1 $2 $RHO $MU)" 1e-9
done
# --- the limits
tiny=1e-9
for law in Beetstra KochHill; do
    compare "$law packed bed eps 0.4, Re -> 0 against Carman-Kozeny" \
        "$(value $law $D 0.4 $tiny $RHO $MU)" "$(ref 'carman()' $D 0.4 $tiny $RHO $MU)" 0.02
done
compare "Gidaspow packed bed eps 0.4, Re -> 0 against Ergun's viscous term" \
    "$(value Gidaspow $D 0.4 $tiny $RHO $MU)" "$(ref 'ergunViscous()' $D 0.4 $tiny $RHO $MU)" 1e-6
for law in Beetstra KochHill Gidaspow SchillerNaumann; do
    compare "$law single sphere, Re -> 0 against Stokes" \
        "$(value $law $D 1 $tiny $RHO $MU)" "$(ref 'stokes' $D 1 $tiny $RHO $MU)" 0.01
done
# --- an unknown law
msg=$(dragLawValue -law Beetstraa -d $D -eps 0.4 -ur 0.01 -rho $RHO -mu $MU 2>&1)
if echo "$msg" | grep -q "Beetstraa" && echo "$msg" | grep -q "Valid drag laws" \
   && echo "$msg" | grep -q "Beetstra" && echo "$msg" | grep -q "KochHill"; then
    echo "PASS unknown law refused: $(echo "$msg" | grep -m1 'Valid drag laws' | sed 's/^ *//')"
else
    echo "FAIL unknown law: $msg"; fails=$((fails + 1))
fi

echo "dragLaws: $fails failed"
[ $fails = 0 ]
