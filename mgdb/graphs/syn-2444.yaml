id: syn-2444
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.12885185609864022, volume: 0.10216882037330914,
  height: 0.6809462915601023}
- {id: 1, label: UNLABELED, length: 0.015342467340093112, volume: 0.006423335600392958,
  height: 0.7483660130718954}
- {id: 2, label: HEAD, length: 0.08845953327320122, volume: 0.12771102546663646, height: 0.8823529411764707}
- {id: 3, label: LEG_B, length: 0.21595190610887702, volume: 0.23917479029698482,
  height: 0.27260348583877997}
- {id: 4, label: BODY, length: 0.07346648306758577, volume: 0.18332955490062722, height: 0.6176470588235295}
- {id: 5, label: ARM_A, length: 0.1743496886631764, volume: 0.10798760674072394, height: 0.8513071895424834}
- {id: 6, label: LEG_A, length: 0.2269159669602904, volume: 0.22972870853170108, height: 0.2601626016260162}
- {id: 7, label: UNLABELED, length: 0.019717413702342153, volume: 0.000906823849467241,
  height: 0.9007352941176471}
- {id: 8, label: UNLABELED, length: 0.017926544347935423, volume: 0.0006045492329781607,
  height: 0.9080882352941178}
- {id: 9, label: UNLABELED, length: 0.013603003264088361, volume: 0.0006801178871004308,
  height: 0.9019607843137255}
- {id: 10, label: UNLABELED, length: 0.025415137173769965, volume: 0.0012846671200785916,
  height: 0.8882352941176471}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 9]
- [7, 9]
- [8, 9]
- [8, 10]
- [9, 10]
