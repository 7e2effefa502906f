id: syn-4348
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.18042240087686504, volume: 0.10086866329573448,
  height: 0.8594470046082949}
- {id: 1, label: UNLABELED, length: 0.013903960602903147, volume: 0.008297679242836769,
  height: 0.75}
- {id: 2, label: HEAD, length: 0.07651268061255556, volume: 0.10994424996758718, height: 0.8452380952380953}
- {id: 3, label: LEG_B, length: 0.20321760588964155, volume: 0.15843381304291457,
  height: 0.204008954008954}
- {id: 4, label: BODY_LEGS, length: 0.13426443147995998, volume: 0.35926358096719824,
  height: 0.588980463980464}
- {id: 5, label: ARM_A, length: 0.16737025204787886, volume: 0.10436924672630624,
  height: 0.8390804597701151}
- {id: 6, label: LEG_A, length: 0.22430866849019584, volume: 0.15882276675742255,
  height: 0.20492470492470494}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
