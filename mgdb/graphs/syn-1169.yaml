id: syn-1169
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.0952165480559327, volume: 0.07993716729208483,
  height: 0.6330114135206321}
- {id: 1, label: LOWBODY, length: 0.0676696159136129, volume: 0.03761235709922332,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.07017916996262724, volume: 0.05951653721965268,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.024934864996938453, volume: 0.016668121127498037,
  height: 0.764179104477612}
- {id: 4, label: LOWBODY, length: 0.06281495777050768, volume: 0.11850946854001224,
  height: 0.6567164179104477}
- {id: 5, label: LEG_B, length: 0.22811473469898327, volume: 0.21790732175582514,
  height: 0.2675646159446669}
- {id: 6, label: HEAD, length: 0.07176942905393185, volume: 0.13221048957151585, height: 0.8871268656716417}
- {id: 7, label: LEG_A, length: 0.22096209962174848, volume: 0.24016057247578326,
  height: 0.2878464818763325}
- {id: 8, label: ARM_A, length: 0.15833857992571748, volume: 0.09747796491840476,
  height: 0.8093403948001925}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [6, 8]
