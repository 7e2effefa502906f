id: syn-4493
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3075
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3075
nodes:
- {id: 0, label: LEG_A, length: 0.22828131834068552, volume: 0.209054818819157, height: 0.3527551942186088}
- {id: 1, label: LEG_A, length: 0.07559738026260414, volume: 0.1365824816285159, height: 0.6527777777777777}
- {id: 2, label: LOWBODY, length: 0.02823072524279497, volume: 0.033279837824140554,
  height: 0.7592592592592592}
- {id: 3, label: LOWBODY, length: 0.10661204078929412, volume: 0.08556465917729539,
  height: 0.6691358024691357}
- {id: 4, label: BODY, length: 0.04851636821953888, volume: 0.07264127037756568, height: 0.8485449735449734}
- {id: 5, label: LEG_B, length: 0.14000713646184654, volume: 0.09105498775234394,
  height: 0.36111111111111116}
- {id: 6, label: ARM_A, length: 0.13098588376342105, volume: 0.10744150688402736,
  height: 0.7682870370370369}
- {id: 7, label: ARM_B, length: 0.1630922002323526, volume: 0.10710364051017822, height: 0.7835185185185185}
- {id: 8, label: HEAD, length: 0.07867694668746224, volume: 0.1572767970267759, height: 0.9785052910052915}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [6, 7]
- [6, 8]
- [7, 8]
