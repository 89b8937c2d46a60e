// Anexo B of Kiyohara (2011), the body of `for j=1:1:n+1` from `calfa` to
// `outpute`, in C++. Names, order and arithmetic follow the listing (including
// `1/limpos1*x` rather than `x/limpos1`); Scilab's n-ary min/max become the
// variadic helpers below. The OCR'd listing breaks a few lines mid-identifier
// ("cu\nrvn1", "velen=0:"); they are read as the obvious `curvn`, `velen=0;`.

#include "anexo_b.hpp"

#include <algorithm>

namespace oracle {
namespace {

// Scilab's min(a, b, ...) and max(a, b, ...) over scalars.
template <class... T>
double min(double a, T... rest) {
  return std::min({a, static_cast<double>(rest)...});
}
template <class... T>
double max(double a, T... rest) {
  return std::max({a, static_cast<double>(rest)...});
}

}  // namespace

AnexoBOutputs anexo_b(const AnexoBInputs& in) {
  // limites para fuzzificar, fazem parte da funcao de pertinencia
  const double limvel1 = 0.9, limvel2 = 0.3, limpos1 = 0.011, limdphi = 0.08;
  // valores para determinar a saida
  const double posbig = 24, posmed = 18, possmall = 12, possmallz = 1;
  const double negbig = -24, negmed = -18, negsmall = -12, negsmallz = -1;

  double phip, phiz, phin, dphip, dphiz, dphin;
  double veldp, veldz, veldn, velep, velez, velen, curvp, curvz, curvn;
  const double x3 = in.phi3, x4 = in.phi3_dot;
  const double calfa1 = in.vel_right, calfa2 = in.vel_left, calfa3 = in.curv;

  if (x3 >= 0) {
    phip = min(1, (1 / limpos1 * x3));
    phiz = max(0, (1 - 1 / limpos1 * x3));
    phin = 0;
  } else {
    phip = 0;
    phiz = max(0, (1 + 1 / limpos1 * x3));
    phin = min(1, (-1 / limpos1 * x3));
  }
  if (x4 >= 0) {
    dphip = min(1, (1 / limdphi * x4));
    dphiz = max(0, (1 - 1 / limdphi * x4));
    dphin = 0;
  } else {
    dphip = 0;
    dphiz = max(0, (1 + 1 / limdphi * x4));
    dphin = min(1, (-1 / limdphi * x4));
  }
  if (calfa1 >= 0) {
    veldp = min(1, (1 / limvel1 * calfa1));
    veldz = max(0, (1 - 1 / limvel1 * calfa1));
    veldn = 0;
  } else {
    veldp = 0;
    veldz = max(0, (1 + 1 / limvel1 * calfa1));
    veldn = min(1, (-1 / limvel1 * calfa1));
  }
  if (calfa2 >= 0) {
    velep = min(1, (1 / limvel1 * calfa2));
    velez = max(0, (1 - 1 / limvel1 * calfa2));
    velen = 0;
  } else {
    velep = 0;
    velez = max(0, (1 + 1 / limvel1 * calfa2));
    velen = min(1, (-1 / limvel1 * calfa2));
  }
  if (calfa3 >= 0) {
    curvp = min(1, (1 / limvel2 * calfa3));
    curvz = max(0, (1 - 1 / limvel2 * calfa3));
    curvn = 0;
  } else {
    curvp = 0;
    curvz = max(0, (1 + 1 / limvel2 * calfa3));
    curvn = min(1, (-1 / limvel2 * calfa3));
  }

  // agora, regras e inferencia
  const double outdpb1 = min(phip, veldp, dphip, curvz);
  const double outdpm1 = max(min(phip, veldz, dphip, curvz), min(phiz, veldp, dphip, curvz));
  const double outdps1 = max(min(phip, veldn, dphip, curvz), min(phiz, veldz, dphip, curvz), min(phin, veldp, dphip, curvz));
  const double outdz1 = max(min(phiz, veldn, dphip, curvz), min(phin, veldz, dphip, curvz));
  const double outdns1 = min(phin, veldn, dphip, curvz);
  const double outdpm2 = min(phip, veldp, dphiz, curvz);
  const double outdps2 = max(min(phip, veldz, dphiz, curvz), min(phiz, veldp, dphiz, curvz));
  const double outdz2 = max(min(phip, veldn, dphiz, curvz), min(phiz, veldz, dphiz, curvz), min(phin, veldp, dphiz, curvz));
  const double outdns2 = max(min(phiz, veldn, dphiz, curvz), min(phin, veldz, dphiz, curvz));
  const double outdnm2 = min(phin, veldn, dphiz, curvz);
  const double outdps3 = min(phip, veldp, dphin, curvz);
  const double outdz3 = max(min(phip, veldz, dphin, curvz), min(phiz, veldp, dphin, curvz));
  const double outdns3 = max(min(phip, veldn, dphin, curvz), min(phiz, veldz, dphin, curvz), min(phin, veldp, dphin, curvz));
  const double outdnm3 = max(min(phiz, veldn, dphin, curvz), min(phin, veldz, dphin, curvz));
  const double outdnb3 = min(phin, veldn, dphin, curvz);
  const double outdpb4 = min(phip, veldp, dphip, curvn);
  const double outdpm4 = max(min(phip, veldz, dphip, curvn), min(phiz, veldp, dphip, curvn));
  const double outdps4 = max(min(phip, veldn, dphip, curvn), min(phiz, veldz, dphip, curvn), min(phin, veldp, dphip, curvn));
  const double outdz4 = max(min(phiz, veldn, dphip, curvn), min(phin, veldz, dphip, curvn));
  const double outdns4 = min(phin, veldn, dphip, curvn);
  const double outdpb5 = min(phip, veldp, dphiz, curvn);
  const double outdpm5 = max(min(phip, veldz, dphiz, curvn), min(phiz, veldp, dphiz, curvn));
  const double outdps5 = max(min(phip, veldn, dphiz, curvn), min(phiz, veldz, dphiz, curvn), min(phin, veldp, dphiz, curvn));
  const double outdpsz5 = min(phiz, veldn, dphiz, curvn);
  const double outdz5 = min(phin, veldz, dphiz, curvn);  // o mapa 5 difere um pouco do estilo dos demais
  const double outdns5 = min(phin, veldn, dphiz, curvn);
  const double outdpm6 = min(phip, veldp, dphin, curvn);
  const double outdps6 = max(min(phip, veldz, dphin, curvn), min(phiz, veldp, dphin, curvn));
  const double outdz6 = max(min(phip, veldn, dphin, curvn), min(phiz, veldz, dphin, curvn), min(phin, veldp, dphin, curvn));
  const double outdns6 = max(min(phiz, veldn, dphin, curvn), min(phin, veldz, dphin, curvn));
  const double outdnm6 = min(phin, veldn, dphin, curvn);
  const double outdpm7 = min(phip, veldp, dphip, curvp);
  const double outdps7 = max(min(phip, veldz, dphip, curvp), min(phiz, veldp, dphip, curvp));
  const double outdz7 = max(min(phip, veldn, dphip, curvp), min(phiz, veldz, dphip, curvp), min(phin, veldp, dphip, curvp));
  const double outdns7 = max(min(phiz, veldn, dphip, curvp), min(phin, veldz, dphip, curvp));
  const double outdnm7 = min(phin, veldn, dphip, curvp);
  const double outdps8 = min(phip, veldp, dphiz, curvp);
  const double outdz8 = min(phip, veldz, dphiz, curvp);  // o mapa 8 difere um pouco dos demais
  const double outdns8 = max(min(phip, veldn, dphiz, curvp), min(phiz, veldz, dphiz, curvp), min(phin, veldp, dphiz, curvp));
  const double outdnsz8 = min(phiz, veldp, dphiz, curvp);
  const double outdnm8 = max(min(phiz, veldn, dphiz, curvp), min(phin, veldz, dphiz, curvp));
  const double outdnb8 = min(phin, veldn, dphiz, curvp);
  const double outdps9 = min(phip, veldp, dphin, curvp);
  const double outdz9 = max(min(phip, veldz, dphin, curvp), min(phiz, veldp, dphin, curvp));
  const double outdns9 = max(min(phip, veldn, dphin, curvp), min(phiz, veldz, dphin, curvp), min(phin, veldp, dphin, curvp));
  const double outdnm9 = max(min(phiz, veldn, dphin, curvp), min(phin, veldz, dphin, curvp));
  const double outdnb9 = min(phin, veldn, dphin, curvp);

  const double outdnb = max(outdnb3, outdnb8, outdnb9);
  const double outdnm = max(outdnm2, outdnm3, outdnm6, outdnm7, outdnm8, outdnm9);
  const double outdns = max(outdns1, outdns2, outdns3, outdns4, outdns5, outdns6, outdns7, outdns8, outdns9);
  const double outdnsz = outdnsz8;
  const double outdz = max(outdz1, outdz2, outdz3, outdz4, outdz5, outdz6, outdz7, outdz8, outdz9);
  const double outdpsz = outdpsz5;
  const double outdps = max(outdps1, outdps2, outdps3, outdps4, outdps5, outdps6, outdps7, outdps8, outdps9);
  const double outdpm = max(outdpm1, outdpm2, outdpm4, outdpm5, outdpm6, outdpm7);
  const double outdpb = max(outdpb1, outdpb4, outdpb5);

  const double outputd = (outdps * possmall + outdns * negsmall + outdpb * posbig + outdnb * negbig + outdnm * negmed +
                          outdpm * posmed + outdpsz * possmallz + outdnsz * negsmallz) /
                         (outdps + outdns + outdz + outdpb + outdnb + outdnm + outdpm + outdpsz + outdnsz);

  const double outepb1 = min(phip, velep, dphip, curvz);
  const double outepm1 = max(min(phip, velez, dphip, curvz), min(phiz, velep, dphip, curvz));
  const double outeps1 = max(min(phip, velen, dphip, curvz), min(phiz, velez, dphip, curvz), min(phin, velep, dphip, curvz));
  const double outez1 = max(min(phiz, velen, dphip, curvz), min(phin, velez, dphip, curvz));
  const double outens1 = min(phin, velen, dphip, curvz);
  const double outepm2 = min(phip, velep, dphiz, curvz);
  const double outeps2 = max(min(phip, velez, dphiz, curvz), min(phiz, velep, dphiz, curvz));
  const double outez2 = max(min(phip, velen, dphiz, curvz), min(phiz, velez, dphiz, curvz), min(phin, velep, dphiz, curvz));
  const double outens2 = max(min(phiz, velen, dphiz, curvz), min(phin, velez, dphiz, curvz));
  const double outenm2 = min(phin, velen, dphiz, curvz);
  const double outeps3 = min(phip, velep, dphin, curvz);
  const double outez3 = max(min(phip, velez, dphin, curvz), min(phiz, velep, dphin, curvz));
  const double outens3 = max(min(phip, velen, dphin, curvz), min(phiz, velez, dphin, curvz), min(phin, velep, dphin, curvz));
  const double outenm3 = max(min(phiz, velen, dphin, curvz), min(phin, velez, dphin, curvz));
  const double outenb3 = min(phin, velen, dphin, curvz);
  const double outepm4 = min(phip, velep, dphip, curvn);
  const double outeps4 = max(min(phip, velez, dphip, curvn), min(phiz, velep, dphip, curvn));
  const double outez4 = max(min(phip, velen, dphip, curvn), min(phiz, velez, dphip, curvn), min(phin, velep, dphip, curvn));
  const double outens4 = max(min(phiz, velen, dphip, curvn), min(phin, velez, dphip, curvn));
  const double outenm4 = min(phin, velen, dphip, curvn);
  const double outeps5 = min(phip, velep, dphiz, curvn);
  const double outez5 = min(phip, velez, dphiz, curvn);
  const double outensz5 = min(phiz, velep, dphiz, curvn);
  const double outens5 = max(min(phip, velen, dphiz, curvn), min(phiz, velez, dphiz, curvn), min(phin, velep, dphiz, curvn));
  const double outenm5 = max(min(phiz, velen, dphiz, curvn), min(phin, velez, dphiz, curvn));
  const double outenb5 = min(phin, velen, dphiz, curvn);
  const double outeps6 = min(phip, velep, dphin, curvn);
  const double outez6 = max(min(phip, velez, dphin, curvn), min(phiz, velep, dphin, curvn));
  const double outens6 = max(min(phip, velen, dphin, curvn), min(phiz, velez, dphin, curvn), min(phin, velep, dphin, curvn));
  const double outenm6 = max(min(phiz, velen, dphin, curvn), min(phin, velez, dphin, curvn));
  const double outenb6 = min(phin, velen, dphin, curvn);
  const double outepb7 = min(phip, velep, dphip, curvp);
  const double outepm7 = max(min(phip, velez, dphip, curvp), min(phiz, velep, dphip, curvp));
  const double outeps7 = max(min(phip, velen, dphip, curvp), min(phiz, velez, dphip, curvp), min(phin, velep, dphip, curvp));
  const double outez7 = max(min(phiz, velen, dphip, curvp), min(phin, velez, dphip, curvp));
  const double outens7 = min(phin, velen, dphip, curvp);
  const double outepb8 = min(phip, velep, dphiz, curvp);
  const double outepm8 = max(min(phip, velez, dphiz, curvp), min(phiz, velep, dphiz, curvp));
  const double outeps8 = max(min(phip, velen, dphiz, curvp), min(phiz, velez, dphiz, curvp), min(phin, velep, dphiz, curvp));
  const double outepsz8 = min(phiz, velen, dphiz, curvp);
  const double outez8 = min(phin, velez, dphiz, curvp);
  const double outens8 = min(phin, velen, dphiz, curvp);
  const double outepm9 = min(phip, velep, dphin, curvp);
  const double outeps9 = max(min(phip, velez, dphin, curvp), min(phiz, velep, dphin, curvp));
  const double outez9 = max(min(phip, velen, dphin, curvp), min(phiz, velez, dphin, curvp), min(phin, velep, dphin, curvp));
  const double outens9 = max(min(phiz, velen, dphin, curvp), min(phin, velez, dphin, curvp));
  const double outenm9 = min(phin, velen, dphin, curvp);

  const double outenb = max(outenb3, outenb5, outenb6);
  const double outenm = max(outenm2, outenm3, outenm4, outenm5, outenm6, outenm9);
  const double outens = max(outens1, outens2, outens3, outens4, outens5, outens6, outens7, outens8, outens9);
  const double outensz = outensz5;
  const double outez = max(outez1, outez2, outez3, outez4, outez5, outez6, outez7, outez8, outez9);
  const double outepsz = outepsz8;
  const double outeps = max(outeps1, outeps2, outeps3, outeps4, outeps5, outeps6, outeps7, outeps8, outeps9);
  const double outepm = max(outepm1, outepm2, outepm4, outepm7, outepm8, outepm9);
  const double outepb = max(outepb1, outepb8, outepb7);

  const double outpute = (outeps * possmall + outens * negsmall + outepb * posbig + outenb * negbig + outenm * negmed +
                          outepm * posmed + outepsz * possmallz + outensz * negsmallz) /
                         (outeps + outens + outez + outepb + outenb + outenm + outepm + outepsz + outensz);

  return {outputd, outpute};
}

}  // namespace oracle
