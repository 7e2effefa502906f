id: syn-3902
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1920
nodes:
- {id: 0, label: UNLABELED, length: 0.03317098126374026, volume: 0.004018215912135012,
  height: 0.9592731829573934}
- {id: 1, label: HEAD, length: 0.12239820871973485, volume: 0.1334047682828824, height: 0.7699362041467304}
- {id: 2, label: ARM_A, length: 0.15738901750674808, volume: 0.0987141709081168, height: 0.7486504723346828}
- {id: 3, label: ARM_B, length: 0.15116303945136053, volume: 0.08398071256362175,
  height: 0.7807017543859651}
- {id: 4, label: UNLABELED, length: 0.01458530754131771, volume: 0.008170372354674525,
  height: 0.6184210526315789}
- {id: 5, label: BODY, length: 0.07050104294766706, volume: 0.17854272702919904, height: 0.5256410256410257}
- {id: 6, label: LEG_B, length: 0.22348422965586617, volume: 0.24055719260648273,
  height: 0.2010055626872058}
- {id: 7, label: LEG_A, length: 0.22730817291356528, volume: 0.25261184034288775,
  height: 0.1951754385964912}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
