id: syn-4464
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_B, length: 0.12172923413097847, volume: 0.09249716132413313,
  height: 0.7513661202185792}
- {id: 1, label: HEAD, length: 0.10319436770044055, volume: 0.1440300462922526, height: 0.8852459016393444}
- {id: 2, label: UNLABELED, length: 0.022229543955898715, volume: 0.008734387282732117,
  height: 0.7486338797814207}
- {id: 3, label: LEG_B, length: 0.2370630780540259, volume: 0.24237924709581626, height: 0.3034304796599879}
- {id: 4, label: LOWBODY, length: 0.06934436783682937, volume: 0.05852039479430519,
  height: 0.6426229508196721}
- {id: 5, label: BODY, length: 0.0549390754271544, volume: 0.09799982531225435, height: 0.6565183450429353}
- {id: 6, label: ARM_A, length: 0.14009042937510874, volume: 0.10961656039828807,
  height: 0.7663934426229508}
- {id: 7, label: LEG_A, length: 0.2514099035195638, volume: 0.24622237750021836, height: 0.2874604544147253}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
