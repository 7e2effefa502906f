id: syn-2273
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18295407378760717, volume: 0.10797342192691028,
  height: 0.7413793103448274}
- {id: 1, label: LEG_B, length: 0.27263791543273885, volume: 0.2475083056478405, height: 0.40394790394790386}
- {id: 2, label: ARM_A, length: 0.038010642357101096, volume: 0.06825732407127755,
  height: 0.7435897435897435}
- {id: 3, label: HEAD_UPARM, length: 0.09682344567380752, volume: 0.17102083962549078,
  height: 0.8910256410256411}
- {id: 4, label: BODY, length: 0.0577607327042602, volume: 0.10533071579583206, height: 0.6402486402486403}
- {id: 5, label: LEG_A, length: 0.2638254068042258, volume: 0.237012987012987, height: 0.2701400254591743}
- {id: 6, label: LOWARM_A, length: 0.08798778324025952, volume: 0.06289640591966172,
  height: 0.7076923076923078}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
