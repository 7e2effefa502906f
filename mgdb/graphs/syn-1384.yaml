id: syn-1384
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2362174634408711, volume: 0.2364908643255151, height: 0.2704128023276959}
- {id: 1, label: ARM_B, length: 0.1622481270000327, volume: 0.10599974083192952, height: 0.7202380952380952}
- {id: 2, label: LOWBODY, length: 0.076302858907166, volume: 0.20344693533756641,
  height: 0.673344017094017}
- {id: 3, label: LEG_A, length: 0.23507288067082818, volume: 0.2337695995853311, height: 0.2843244226222949}
- {id: 4, label: HEAD_UPARM, length: 0.11406426688419648, volume: 0.124659841907477,
  height: 0.8925518925518926}
- {id: 5, label: BODY, length: 0.049810574758384726, volume: 0.06336659323571336,
  height: 0.8333333333333334}
- {id: 6, label: ARM_A, length: 0.12628382833852086, volume: 0.03226642477646754,
  height: 0.9700854700854701}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
