id: syn-4550
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.02843666828078783, volume: 0.0012177089675567538,
  height: 0.975}
- {id: 1, label: ARM_B, length: 0.19039900984237298, volume: 0.10394015830216577,
  height: 0.8023674242424241}
- {id: 2, label: LEG_B, length: 0.1631017648033405, volume: 0.14255892841610854, height: 0.18338557993730406}
- {id: 3, label: BODY_LEGS, length: 0.1528056056358988, volume: 0.39210228755327475,
  height: 0.47779882154882164}
- {id: 4, label: LEG_A, length: 0.17644902740000848, volume: 0.12429329390275723,
  height: 0.15982404692082108}
- {id: 5, label: HEAD, length: 0.06956375822686053, volume: 0.11759589458119508, height: 0.7209821428571428}
- {id: 6, label: ARM_A, length: 0.21924416581073106, volume: 0.11829172827694182,
  height: 0.8053188131313133}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
