id: syn-3864
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_B, length: 0.22464844803069595, volume: 0.24078561407983673,
  height: 0.3925011865211202}
- {id: 1, label: LEG_A, length: 0.24350346246152857, volume: 0.2346639459252646, height: 0.37278911564625833}
- {id: 2, label: BODY, length: 0.07740927762821732, volume: 0.20494834842494578, height: 0.8734693877551021}
- {id: 3, label: ARM_B, length: 0.17034189755618373, volume: 0.09437571738298685,
  height: 0.7686136523574948}
- {id: 4, label: ARM_A, length: 0.19333090826988042, volume: 0.09973217701823746,
  height: 0.7736668861092825}
- {id: 5, label: HEAD, length: 0.0907660060534941, volume: 0.12549419716872845, height: 0.9645408163265305}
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
