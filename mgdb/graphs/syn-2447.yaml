id: syn-2447
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1617561892257325, volume: 0.09917227508315928, height: 0.7837606837606836}
- {id: 1, label: BODY, length: 0.07009052874897417, volume: 0.16175446739382687, height: 0.6666666666666669}
- {id: 2, label: UNLABELED, length: 0.013376983277816612, volume: 0.008509321574998065,
  height: 0.7692307692307692}
- {id: 3, label: HEAD, length: 0.08812897906725621, volume: 0.12910961553337974, height: 0.8910256410256411}
- {id: 4, label: LEG_B, length: 0.23652573921994605, volume: 0.2550475748433511, height: 0.2764423076923077}
- {id: 5, label: ARM_A, length: 0.17856534896477216, volume: 0.10760423918929372,
  height: 0.8663558663558664}
- {id: 6, label: LEG_A, length: 0.2095565641423734, volume: 0.23710064206699155, height: 0.4682692307692307}
- {id: 7, label: UNLABELED, length: 0.021880390305919168, volume: 0.0007735746886361879,
  height: 0.9179487179487179}
- {id: 8, label: UNLABELED, length: 0.02011927704720978, volume: 0.0009282896263634253,
  height: 0.8999999999999998}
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
- [5, 7]
- [5, 8]
- [7, 8]
