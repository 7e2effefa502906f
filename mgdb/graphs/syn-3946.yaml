id: syn-3946
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3150
nodes:
- {id: 0, label: LOWBODY, length: 0.09736587663688027, volume: 0.2478289047310434,
  height: 0.7596153846153845}
- {id: 1, label: LEG_A, length: 0.24769352519992902, volume: 0.20583279325988332,
  height: 0.30940170940170936}
- {id: 2, label: LEG_B, length: 0.20318867184941633, volume: 0.18872326636422554,
  height: 0.43824175824175826}
- {id: 3, label: BODY, length: 0.034298743597214236, volume: 0.05405055087491899,
  height: 0.8999999999999999}
- {id: 4, label: ARM_A, length: 0.188230921214768, volume: 0.11237848347375243, height: 0.8153846153846154}
- {id: 5, label: ARM_B, length: 0.1598611917421542, volume: 0.07828904731043422, height: 0.8846153846153845}
- {id: 6, label: HEAD, length: 0.06936106975963814, volume: 0.11289695398574207, height: 0.9730769230769232}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
