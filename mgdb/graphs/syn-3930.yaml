id: syn-3930
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2790
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2790
nodes:
- {id: 0, label: LEG_B, length: 0.2229640767128036, volume: 0.2235499128703012, height: 0.3360433604336043}
- {id: 1, label: LEG_A, length: 0.23665970873315947, volume: 0.23612148369429922,
  height: 0.3354866494401378}
- {id: 2, label: BODY, length: 0.0867027219811494, volume: 0.21583271097834206, height: 0.7854938271604938}
- {id: 3, label: ARM_A, length: 0.1684691537300826, volume: 0.10617376151356733, height: 0.7151124338624337}
- {id: 4, label: ARM_B, length: 0.16112409858775392, volume: 0.08613393079412497,
  height: 0.6949588477366252}
- {id: 5, label: UNLABELED, length: 0.028256826679537723, volume: 0.0016181229773462784,
  height: 0.4666666666666666}
- {id: 6, label: HEAD, length: 0.0958234135755134, volume: 0.13057007717201893, height: 0.9215856481481479}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
