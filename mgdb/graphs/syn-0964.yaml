id: syn-0964
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020296327652446374, volume: 0.0010527239231511536,
  height: 0.4885057471264368}
- {id: 1, label: UNLABELED, length: 0.019867406530494156, volume: 0.0009649969295552242,
  height: 0.4885057471264368}
- {id: 2, label: ARM_B, length: 0.16135355216972155, volume: 0.10939556101412407,
  height: 0.6320420036895132}
- {id: 3, label: LEG_B, length: 0.21931864662350567, volume: 0.23177471708044564,
  height: 0.3490847169008089}
- {id: 4, label: LOWBODY, length: 0.07646939033053009, volume: 0.18387577857706816,
  height: 0.5747126436781609}
- {id: 5, label: LEG_A, length: 0.2375404946167509, volume: 0.252478287569085, height: 0.23624172762103784}
- {id: 6, label: BODY, length: 0.018021023006481156, volume: 0.014211772962540576,
  height: 0.6781609195402298}
- {id: 7, label: HEAD, length: 0.07892460756089152, volume: 0.11904553030967628, height: 0.7753147235905855}
- {id: 8, label: ARM_A, length: 0.16820855150917854, volume: 0.08720063163435389,
  height: 0.8449644225506294}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
