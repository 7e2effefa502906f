id: syn-0208
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18267621538620293, volume: 0.13025927650985872,
  height: 0.9019001325673882}
- {id: 1, label: LEG_B, length: 0.23246732219480357, volume: 0.21549448843347305,
  height: 0.2606080855329101}
- {id: 2, label: BODY, length: 0.09130379187059307, volume: 0.21207886974072349, height: 0.6446414182111201}
- {id: 3, label: HEAD, length: 0.06731141272123643, volume: 0.07654090979661543, height: 0.8688845401174169}
- {id: 4, label: LEG_A, length: 0.24356504244096103, volume: 0.24607980127309423,
  height: 0.25610482430017856}
- {id: 5, label: ARM_A, length: 0.182676215386203, volume: 0.11954665424623506, height: 0.9019001325673882}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
