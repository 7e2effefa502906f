id: syn-3761
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.15474536699992722, volume: 0.10597504924491133,
  height: 0.7230885311871227}
- {id: 1, label: LEG_B, length: 0.26577278614725425, volume: 0.2609323703217334, height: 0.2899571341090018}
- {id: 2, label: BODY, length: 0.0746225660172627, volume: 0.1634931057124097, height: 0.6917659804983749}
- {id: 3, label: HEAD, length: 0.08071482964614143, volume: 0.12330925804333549, height: 0.9069416498993964}
- {id: 4, label: LEG_A, length: 0.2711884890410608, volume: 0.24885095206828625, height: 0.2837878333832784}
- {id: 5, label: ARM_A, length: 0.15295596214835366, volume: 0.09743926460932369,
  height: 0.7489165763813651}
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
