id: syn-3917
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2280
nodes:
- {id: 0, label: ARM_A, length: 0.18256178891772662, volume: 0.08567018266014922,
  height: 0.773191094619666}
- {id: 1, label: BODY_ARM, length: 0.12479383996163482, volume: 0.25649601234885516,
  height: 0.7272727272727272}
- {id: 2, label: HEAD_UPARM, length: 0.07897175074859504, volume: 0.13879598662207357,
  height: 0.9220779220779218}
- {id: 3, label: LEG_A, length: 0.24633092913230784, volume: 0.1764857216362233, height: 0.22390013087687502}
- {id: 4, label: BODY, length: 0.05352053611957531, volume: 0.11718549009518908, height: 0.5574795574795575}
- {id: 5, label: LEG_B, length: 0.2463273902930029, volume: 0.15680473372781065, height: 0.25472772841193897}
- {id: 6, label: LOWARM_A, length: 0.06749376482715749, volume: 0.06856187290969899,
  height: 0.6051948051948052}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
