id: syn-1028
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.0224036050193142, volume: 0.0010554089709762535,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.0219301509262778, volume: 0.000967458223394899,
  height: 0.5743243243243243}
- {id: 2, label: ARM_B, length: 0.16772158556585495, volume: 0.09349164467897979,
  height: 0.7422037422037422}
- {id: 3, label: BODY, length: 0.028070569313234768, volume: 0.04080914687774847,
  height: 0.7693693693693693}
- {id: 4, label: LEG_B, length: 0.24333715112971674, volume: 0.231750219876869, height: 0.41453615777940106}
- {id: 5, label: HEAD_UPARM, length: 0.09105506505495789, volume: 0.1562005277044855,
  height: 0.8986486486486487}
- {id: 6, label: LOWBODY, length: 0.07819318639658708, volume: 0.13553210202286722,
  height: 0.6493416493416495}
- {id: 7, label: LEG_A, length: 0.25614760063110986, volume: 0.24511873350923485,
  height: 0.27764127764127755}
- {id: 8, label: ARM_A, length: 0.09114108596294672, volume: 0.09507475813544417,
  height: 0.7168168168168169}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 8]
