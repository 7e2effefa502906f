id: syn-3971
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4050
nodes:
- {id: 0, label: ARM_A, length: 0.16910049238528418, volume: 0.08883214621690633,
  height: 0.8136867088607594}
- {id: 1, label: HEAD_UPARM, length: 0.2686009035209852, volume: 0.23478027146888858,
  height: 0.7658227848101266}
- {id: 2, label: BODY, length: 0.06921158569084347, volume: 0.1698696411772611, height: 0.5388788426763109}
- {id: 3, label: LEG_B, length: 0.221888508514565, volume: 0.25157908883214625, height: 0.2390678941311852}
- {id: 4, label: LEG_A, length: 0.04314393374243912, volume: 0.0916543475339336, height: 0.4203586497890295}
- {id: 5, label: LEG_B, length: 0.03839629242026912, volume: 0.023921515925278858,
  height: 0.3303194695599759}
- {id: 6, label: LEG_A, length: 0.18965828372561383, volume: 0.13936298884558526,
  height: 0.1791538373816855}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
