id: syn-3877
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1170
nodes:
- {id: 0, label: LEG_B, length: 0.24171608172848202, volume: 0.24587131721495575,
  height: 0.3602457218078104}
- {id: 1, label: LEG_A, length: 0.2266367605611171, volume: 0.24230413528867753, height: 0.39767779390420904}
- {id: 2, label: BODY, length: 0.06869603239748673, volume: 0.17373497159466247, height: 0.8357632933104633}
- {id: 3, label: ARM_A, length: 0.20394627127239653, volume: 0.10595851499537588,
  height: 0.782875929102344}
- {id: 4, label: ARM_B, length: 0.1650210461326811, volume: 0.09235037653587, height: 0.8100978336827395}
- {id: 5, label: HEAD, length: 0.09398380790783657, volume: 0.13978068437045846, height: 0.9769700332963374}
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
