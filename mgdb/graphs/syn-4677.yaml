id: syn-4677
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 105
nodes:
- {id: 0, label: UNLABELED, length: 0.013689983380678554, volume: 0.0007299802905321557,
  height: 0.5}
- {id: 1, label: ARM_A, length: 0.18737151427026233, volume: 0.12460763559383896,
  height: 0.7029411764705883}
- {id: 2, label: UNLABELED, length: 0.0166252899179956, volume: 0.0010949704357982335,
  height: 0.5099999999999999}
- {id: 3, label: HEAD, length: 0.07539062857898514, volume: 0.11716183663041098, height: 0.9128571428571427}
- {id: 4, label: BODY_LEGS, length: 0.17360885280199478, volume: 0.43609022556390975,
  height: 0.6023569023569024}
- {id: 5, label: ARM_B, length: 0.16521164250365433, volume: 0.08832761515439082,
  height: 0.839375}
- {id: 6, label: LEG_A, length: 0.03072585856035681, volume: 0.036426016497554566,
  height: 0.36296296296296293}
- {id: 7, label: LEG_B, length: 0.11891226338389678, volume: 0.06182933060807358,
  height: 0.18111111111111108}
- {id: 8, label: LEG_A, length: 0.024644696513734844, volume: 0.013066647200525586,
  height: 0.3}
- {id: 9, label: LEG_B, length: 0.15469807717781558, volume: 0.1186217972114753, height: 0.1872401433691757}
- {id: 10, label: UNLABELED, length: 0.03912119291062527, volume: 0.0020439448134900355,
  height: 0.7295238095238096}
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
- [4, 6]
- [4, 9]
- [5, 10]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
