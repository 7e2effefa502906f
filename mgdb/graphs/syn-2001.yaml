id: syn-2001
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+kick_r+kick_r+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: kick_r
  left_arm_pose: kick_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2582648202495219, volume: 0.22533867582522418,
  height: 0.8955022892539725}
- {id: 1, label: LEG_B, length: 0.23315043525825208, volume: 0.23526044647967945,
  height: 0.3903958207755675}
- {id: 2, label: BODY, length: 0.0811676613461393, volume: 0.18736882274375122, height: 0.6648206751054851}
- {id: 3, label: LEG_A, length: 0.24942078839395243, volume: 0.24661324174775806,
  height: 0.2509704641350211}
- {id: 4, label: ARM_A, length: 0.17799629475213435, volume: 0.10541881320358709,
  height: 0.7885331347728965}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
