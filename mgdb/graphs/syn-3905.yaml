id: syn-3905
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1920
nodes:
- {id: 0, label: HEAD, length: 0.09205203328035944, volume: 0.12930256542477764, height: 0.71796875}
- {id: 1, label: ARM_B, length: 0.16980598186564433, volume: 0.09617120020626531,
  height: 0.775}
- {id: 2, label: ARM_A, length: 0.2094887177627863, volume: 0.10390614928451722, height: 0.8003787878787878}
- {id: 3, label: BODY_LEGS, length: 0.17686500143879594, volume: 0.46383911305917236,
  height: 0.4436728395061728}
- {id: 4, label: LEG_B, length: 0.1761926658313269, volume: 0.10300373855872116, height: 0.12722222222222224}
- {id: 5, label: LEG_A, length: 0.17559559982108713, volume: 0.10377723346654635,
  height: 0.11763888888888888}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
