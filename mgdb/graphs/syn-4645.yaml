id: syn-4645
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.16037331026697169, volume: 0.08102633355840648,
  height: 0.8970588235294117}
- {id: 1, label: BODY, length: 0.0255488085730347, volume: 0.03533648435741616, height: 0.8455882352941176}
- {id: 2, label: HEAD, length: 0.0682276177751106, volume: 0.11703803736214269, height: 0.9558823529411767}
- {id: 3, label: ARM_B, length: 0.18673748576814855, volume: 0.11996398829619626,
  height: 0.7243697478991598}
- {id: 4, label: LOWBODY, length: 0.0674263830965052, volume: 0.1420211568759847,
  height: 0.7279411764705882}
- {id: 5, label: LEG_B, length: 0.25202731520484417, volume: 0.267987095806137, height: 0.3167892156862746}
- {id: 6, label: LEG_A, length: 0.23965907931538502, volume: 0.2366269037437167, height: 0.3665966386554622}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
