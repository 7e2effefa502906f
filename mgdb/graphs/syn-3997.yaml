id: syn-3997
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.16630663845487417, volume: 0.09743182419909982,
  height: 0.7025641025641024}
- {id: 1, label: LEG_A, length: 0.25810189906844955, volume: 0.23206248345247552,
  height: 0.26212560386473416}
- {id: 2, label: BODY, length: 0.08991889120093653, volume: 0.21445591739475778, height: 0.6727777777777778}
- {id: 3, label: UNLABELED, length: 0.013330043990540587, volume: 0.007413290971670638,
  height: 0.7866666666666666}
- {id: 4, label: HEAD, length: 0.08885200049724434, volume: 0.11834789515488484, height: 0.8999999999999999}
- {id: 5, label: LEG_B, length: 0.2103835675301854, volume: 0.23735769128938314, height: 0.34567901234567905}
- {id: 6, label: ARM_B, length: 0.1731069592577695, volume: 0.09293089753772836, height: 0.8079012345679013}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
