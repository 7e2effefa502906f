id: syn-0808
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.211242039549069, volume: 0.16882398495408787, height: 0.6648841354723707}
- {id: 1, label: LEG_B, length: 0.22078599422592174, volume: 0.20964708485451936,
  height: 0.24324324324324326}
- {id: 2, label: BODY, length: 0.07017799594960249, volume: 0.15787144595641114, height: 0.6136363636363635}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.26854628666860814, volume: 0.23110963602168383,
  height: 0.8768115942028987}
- {id: 4, label: LEG_A, length: 0.2292476836067986, volume: 0.23254784821329794, height: 0.24944567627494452}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
