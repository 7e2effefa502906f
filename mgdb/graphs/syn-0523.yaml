id: syn-0523
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17868134974627797, volume: 0.10318356288101149,
  height: 0.8157894736842105}
- {id: 1, label: BODY, length: 0.08241639785449348, volume: 0.19169112666516142, height: 0.5271929824561403}
- {id: 2, label: HEAD, length: 0.09158391180371311, volume: 0.12158500790246105, height: 0.7425986842105262}
- {id: 3, label: LEG_B, length: 0.23408890454905198, volume: 0.24757281553398056,
  height: 0.21675900277008306}
- {id: 4, label: ARM_A, length: 0.1772292332269287, volume: 0.10442537818920748, height: 0.8157894736842105}
- {id: 5, label: LEG_A, length: 0.23600020281953468, volume: 0.23154210882817788,
  height: 0.21662387676508338}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
