id: syn-3885
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1320
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1328926753686402, volume: 0.3512444160816847,
  height: 0.7197501951600315}
- {id: 1, label: LEG_A, length: 0.11954033093175784, volume: 0.10925335035098914,
  height: 0.3934426229508197}
- {id: 2, label: LEG_A, length: 0.19690687483002658, volume: 0.15698787492022973,
  height: 0.3833950290851401}
- {id: 3, label: LEG_B, length: 0.10373618144759846, volume: 0.03905552010210594,
  height: 0.09562841530054647}
- {id: 4, label: BODY, length: 0.016500863577087344, volume: 0.02463305679642629,
  height: 0.8852459016393441}
- {id: 5, label: ARM_A, length: 0.17950404998651193, volume: 0.10963624760689215,
  height: 0.7923497267759562}
- {id: 6, label: ARM_B, length: 0.1641427838783232, volume: 0.08972559029993617, height: 0.8247162673392182}
- {id: 7, label: HEAD, length: 0.08677623998005446, volume: 0.1194639438417358, height: 0.9600409836065573}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
