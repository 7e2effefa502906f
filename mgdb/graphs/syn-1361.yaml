id: syn-1361
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.2006899604264771, volume: 0.09931325937665084, height: 0.6606824548001018}
- {id: 1, label: LOWBODY, length: 0.07766878036242059, volume: 0.17010036978341259,
  height: 0.6428571428571428}
- {id: 2, label: BODY, length: 0.022763839500064397, volume: 0.026281035393555207,
  height: 0.7489177489177489}
- {id: 3, label: HEAD_UPARM, length: 0.09396411470720316, volume: 0.17445853143159007,
  height: 0.8893698893698893}
- {id: 4, label: LEG_B, length: 0.26661702833298745, volume: 0.21922873745377708,
  height: 0.2735930735930735}
- {id: 5, label: LOWARM_A, length: 0.07789193368214548, volume: 0.06114632857897518,
  height: 0.7152847152847153}
- {id: 6, label: LEG_A, length: 0.2604043429887017, volume: 0.24947173798203912, height: 0.2947487295313383}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
