id: syn-4198
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 600
nodes:
- {id: 0, label: BODY, length: 0.11068600172061943, volume: 0.2869088058531487, height: 0.6603535353535354}
- {id: 1, label: HEAD, length: 0.07102772223472471, volume: 0.10804807943558924, height: 0.9155982905982905}
- {id: 2, label: ARM_B, length: 0.16958168517348207, volume: 0.09720407629997387,
  height: 0.7937242798353912}
- {id: 3, label: ARM_A, length: 0.20733252585222492, volume: 0.10621897047295532,
  height: 0.7413194444444444}
- {id: 4, label: LEG_B, length: 0.22443624755724748, volume: 0.2027697935719885, height: 0.34799382716049376}
- {id: 5, label: LEG_A, length: 0.21693581746170137, volume: 0.19885027436634442,
  height: 0.2569444444444444}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [4, 5]
