id: syn-0386
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17778181126188566, volume: 0.09452815226011103,
  height: 0.8685787671232876}
- {id: 1, label: LEG_B, length: 0.25479260981503493, volume: 0.2715305313243458, height: 0.2688604327972999}
- {id: 2, label: BODY, length: 0.07638444814195547, volume: 0.17589214908802542, height: 0.684779299847793}
- {id: 3, label: HEAD, length: 0.07917475112916485, volume: 0.11007137192704204, height: 0.9031963470319636}
- {id: 4, label: ARM_A, length: 0.1919182030639088, volume: 0.14607454401268838, height: 0.7330240094270142}
- {id: 5, label: LEG_A, length: 0.21994817658805024, volume: 0.20190325138778753,
  height: 0.4406963470319635}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
