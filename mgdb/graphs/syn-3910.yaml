id: syn-3910
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2190
nodes:
- {id: 0, label: LEG_A, length: 0.26021105878984185, volume: 0.25866954527054375,
  height: 0.25754985754985743}
- {id: 1, label: LEG_B, length: 0.23482328690180307, volume: 0.2226420186209688, height: 0.25811965811965804}
- {id: 2, label: BODY, length: 0.09005878805815384, volume: 0.21387127243287005, height: 0.6354166666666666}
- {id: 3, label: ARM_A, length: 0.14849706353366013, volume: 0.09796248819322627,
  height: 0.7932692307692307}
- {id: 4, label: HEAD, length: 0.09215538296138724, volume: 0.1256240723249224, height: 0.8567119155354449}
- {id: 5, label: ARM_B, length: 0.17425441975515393, volume: 0.08123060315746862,
  height: 0.8576007326007326}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
