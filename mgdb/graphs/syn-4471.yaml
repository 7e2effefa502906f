id: syn-4471
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.1811143526246803, volume: 0.11794283697953423, height: 0.7640642939150403}
- {id: 1, label: LEG_B, length: 0.20575360524035138, volume: 0.14308398023994354,
  height: 0.210462837328509}
- {id: 2, label: HEAD, length: 0.0945664258072698, volume: 0.1444954128440367, height: 0.8945273631840797}
- {id: 3, label: BODY_LEGS, length: 0.13219517510206744, volume: 0.33539167254763586,
  height: 0.6121772091921345}
- {id: 4, label: LEG_A, length: 0.21457782206539944, volume: 0.15419901199717712,
  height: 0.21091512136288257}
- {id: 5, label: ARM_A, length: 0.17179261916023153, volume: 0.10488708539167255,
  height: 0.7755223880597016}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
