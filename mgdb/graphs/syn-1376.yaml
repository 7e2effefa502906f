id: syn-1376
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14511013064897216, volume: 0.12668896321070236,
  height: 0.716383049716383}
- {id: 1, label: LEG_B, length: 0.22246830453812003, volume: 0.21204013377926423,
  height: 0.2466466466466465}
- {id: 2, label: LOWBODY, length: 0.014108642442160554, volume: 0.0191304347826087,
  height: 0.5555555555555555}
- {id: 3, label: BODY, length: 0.016970826740640224, volume: 0.015518394648829432,
  height: 0.777027027027027}
- {id: 4, label: HEAD, length: 0.0820407198831132, volume: 0.11210702341137124, height: 0.8986486486486486}
- {id: 5, label: LOWBODY, length: 0.07638377763623305, volume: 0.16040133779264215,
  height: 0.6621621621621622}
- {id: 6, label: LOWBODY, length: 0.018242195498384937, volume: 0.01605351170568562,
  height: 0.5472972972972973}
- {id: 7, label: ARM_A, length: 0.2054653498436596, volume: 0.1426086956521739, height: 0.7109609609609611}
- {id: 8, label: LEG_A, length: 0.21921005276871625, volume: 0.19545150501672243,
  height: 0.24638592080452532}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
