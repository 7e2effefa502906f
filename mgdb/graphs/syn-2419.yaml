id: syn-2419
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10510120035724062, volume: 0.0755528719148615,
  height: 0.604044117647059}
- {id: 1, label: BODY, length: 0.07197979424157842, volume: 0.04241829572043173, height: 0.713235294117647}
- {id: 2, label: ARM_B, length: 0.07549745050096697, volume: 0.0645331723148917, height: 0.7843137254901962}
- {id: 3, label: UNLABELED, length: 0.014676202826435121, volume: 0.006340101139708657,
  height: 0.7352941176470589}
- {id: 4, label: LEG_B, length: 0.20265484931409777, volume: 0.21420484564872821,
  height: 0.27841812400635924}
- {id: 5, label: LOWBODY, length: 0.06784171713267813, volume: 0.11978262510378142,
  height: 0.6108193277310925}
- {id: 6, label: HEAD, length: 0.09232826888367815, volume: 0.13895388331194808, height: 0.8668730650154799}
- {id: 7, label: LEG_A, length: 0.21442856329576412, volume: 0.2328477620952525, height: 0.26593137254901966}
- {id: 8, label: ARM_A, length: 0.15549195344756053, volume: 0.10536644275039626,
  height: 0.795098039215686}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
