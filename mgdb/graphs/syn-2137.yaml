id: syn-2137
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21504893834418787, volume: 0.23084979054458407,
  height: 0.4510395707578806}
- {id: 1, label: LOWBODY, length: 0.07304520510763915, volume: 0.1399611011370437,
  height: 0.6979376257545272}
- {id: 2, label: LEG_A, length: 0.2442980017540433, volume: 0.2711699581089168, height: 0.27395747031206863}
- {id: 3, label: LOWBODY, length: 0.10524204956472412, volume: 0.03381208856971873,
  height: 0.7416163648558014}
- {id: 4, label: ARM_B, length: 0.15006157640982803, volume: 0.11033812088569718,
  height: 0.8062122736418512}
- {id: 5, label: BODY, length: 0.018701701875349374, volume: 0.021693596648713346,
  height: 0.8251173708920188}
- {id: 6, label: HEAD, length: 0.05218557309927763, volume: 0.12492519449431477, height: 0.9225352112676055}
- {id: 7, label: ARM_A, length: 0.14141695384495065, volume: 0.06725014961101136,
  height: 0.8008048289738429}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
