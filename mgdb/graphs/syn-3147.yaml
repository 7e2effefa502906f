id: syn-3147
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19665502307255112, volume: 0.16150943396226417,
  height: 0.595854377104377}
- {id: 1, label: LEG_B, length: 0.23939447385259702, volume: 0.20460377358490567,
  height: 0.20815715292459477}
- {id: 2, label: UNLABELED, length: 0.01522651927738107, volume: 0.006943396226415094,
  height: 0.4419191919191919}
- {id: 3, label: BODY, length: 0.07239217049113345, volume: 0.15969811320754718, height: 0.5461229946524064}
- {id: 4, label: HEAD, length: 0.08054832234942198, volume: 0.11728301886792454, height: 0.7493315508021389}
- {id: 5, label: LEG_A, length: 0.23069693929003268, volume: 0.24332075471698117,
  height: 0.23210831721470027}
- {id: 6, label: ARM_A, length: 0.16508655166688263, volume: 0.10664150943396226,
  height: 0.818526170798898}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
