id: syn-4338
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_26:30'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.19342460039293435, volume: 0.09779222538263577,
  height: 0.8155844155844155}
- {id: 1, label: LEG_B, length: 0.2445798711835492, volume: 0.2513883245293241, height: 0.26167449571704876}
- {id: 2, label: BODY, length: 0.08814269248061292, volume: 0.2201002302587024, height: 0.6695526695526696}
- {id: 3, label: HEAD, length: 0.07451972960798703, volume: 0.11391033455234997, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.2385977853942548, volume: 0.23662467831504805, height: 0.2682100508187463}
- {id: 5, label: ARM_A, length: 0.16073532094066198, volume: 0.08018420696193958,
  height: 0.8164502164502163}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
