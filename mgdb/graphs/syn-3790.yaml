id: syn-3790
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1200
nodes:
- {id: 0, label: ARM_A, length: 0.13442193537237945, volume: 0.0984955638420985, height: 0.7210884353741495}
- {id: 1, label: BODY, length: 0.04982921062461006, volume: 0.025073935965025072,
  height: 0.7759740259740259}
- {id: 2, label: LEG_A, length: 0.1978678885460351, volume: 0.12344091552012344, height: 0.16321516321516316}
- {id: 3, label: BODY_LEGS, length: 0.185496698309859, volume: 0.41172688697441173,
  height: 0.5848345203183912}
- {id: 4, label: HEAD_UPARM, length: 0.09038756890169095, volume: 0.14915777292014917,
  height: 0.9017857142857142}
- {id: 5, label: LEG_B, length: 0.19248560790296754, volume: 0.10981098109810981,
  height: 0.17291280148423005}
- {id: 6, label: ARM_B, length: 0.14951109034245808, volume: 0.0822939436800823, height: 0.6753246753246753}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
