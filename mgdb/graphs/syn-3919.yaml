id: syn-3919
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2340
nodes:
- {id: 0, label: LEG_A, length: 0.23284251300549152, volume: 0.12263417163598651,
  height: 0.20467836257309946}
- {id: 1, label: LOWARM_A, length: 0.057285100240553784, volume: 0.08568835882810474,
  height: 0.6310916179337231}
- {id: 2, label: LEG_B, length: 0.21236367585727242, volume: 0.11537464350531501,
  height: 0.19324045407636742}
- {id: 3, label: HEAD_UPARM, length: 0.10717030424064551, volume: 0.17733990147783252,
  height: 0.9076023391812864}
- {id: 4, label: BODY_LEGS, length: 0.08271120972898086, volume: 0.1775991703396422,
  height: 0.5}
- {id: 5, label: BODY, length: 0.12793614779057677, volume: 0.21558205859476276, height: 0.6976264189886482}
- {id: 6, label: ARM_A, length: 0.17969104913647907, volume: 0.10578169561835624,
  height: 0.7623951182303584}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
