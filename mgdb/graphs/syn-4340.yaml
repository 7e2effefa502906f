id: syn-4340
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 960
nodes:
- {id: 0, label: BODY_LEGS, length: 0.47439966815482365, volume: 0.6398722044728434,
  height: 0.3851351351351352}
- {id: 1, label: ARM_A, length: 0.20402090282437227, volume: 0.09329073482428113,
  height: 0.6880630630630631}
- {id: 2, label: BODY, length: 0.017991611829173058, volume: 0.014057507987220446,
  height: 0.7837837837837838}
- {id: 3, label: HEAD_UPARM, length: 0.12782831969808844, volume: 0.15412140575079872,
  height: 0.8986486486486487}
- {id: 4, label: ARM_B, length: 0.17575949749354247, volume: 0.09865814696485622,
  height: 0.6952702702702702}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
