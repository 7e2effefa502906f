id: syn-4346
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.1626041362754408, volume: 0.08282416836388322, height: 0.8533333333333334}
- {id: 1, label: HEAD, length: 0.0809617704435647, volume: 0.12342158859470469, height: 0.8494444444444443}
- {id: 2, label: LEG_B, length: 0.25471085997986354, volume: 0.2541751527494908, height: 0.24547101449275346}
- {id: 3, label: BODY, length: 0.01590567085754424, volume: 0.013441955193482688,
  height: 0.7388888888888889}
- {id: 4, label: LOWBODY, length: 0.0793903636617032, volume: 0.1959266802443992,
  height: 0.6307291666666667}
- {id: 5, label: ARM_A, length: 0.1358594564453586, volume: 0.08920570264765784, height: 0.8004807692307692}
- {id: 6, label: LEG_A, length: 0.24724380477407557, volume: 0.24046164290563474,
  height: 0.24547101449275346}
- {id: 7, label: UNLABELED, length: 0.023323937562449316, volume: 0.0005431093007467752,
  height: 0.9864583333333333}
edges:
- [0, 1]
- [0, 3]
- [0, 7]
- [1, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
