id: syn-1927
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16426531291903004, volume: 0.11781506604784008,
  height: 0.5962355798421373}
- {id: 1, label: LEG_B, length: 0.15283362780870094, volume: 0.08648696893966441,
  height: 0.17740046838407492}
- {id: 2, label: LEG_A, length: 0.05946482717556384, volume: 0.09130667618707607,
  height: 0.3972677595628415}
- {id: 3, label: LOWBODY, length: 0.05848018713475435, volume: 0.0590860406997501,
  height: 0.4759562841530054}
- {id: 4, label: LOWBODY, length: 0.018219143525387126, volume: 0.040967511602998934,
  height: 0.46265938069216755}
- {id: 5, label: HEAD, length: 0.0881805141765641, volume: 0.12138521956444129, height: 0.8678881388621025}
- {id: 6, label: BODY, length: 0.06994687596516444, volume: 0.135308818279186, height: 0.5987509758001561}
- {id: 7, label: LEG_A, length: 0.23224067128104614, volume: 0.25678329168154235,
  height: 0.2472027062190997}
- {id: 8, label: ARM_A, length: 0.15636884001378898, volume: 0.0908604069975009, height: 0.7915690866510539}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 8]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
