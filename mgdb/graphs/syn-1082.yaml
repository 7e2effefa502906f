id: syn-1082
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.0981998279131779, volume: 0.0797978918024218,
  height: 0.6281094527363184}
- {id: 1, label: LOWBODY, length: 0.0679687318286896, volume: 0.03745970903388797,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.07048937870785627, volume: 0.059848418851816354,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.02110438930432882, volume: 0.01263176234863664, height: 0.7686567164179104}
- {id: 4, label: LEG_B, length: 0.22802916953032262, volume: 0.2221447861311961, height: 0.26738259919912627}
- {id: 5, label: LOWBODY, length: 0.06870703890512689, volume: 0.13076051920899032,
  height: 0.6572139303482586}
- {id: 6, label: HEAD, length: 0.06529562508188654, volume: 0.12161338095652931, height: 0.8945273631840797}
- {id: 7, label: LEG_A, length: 0.21914743318163973, volume: 0.23233731161250978,
  height: 0.2876687988628286}
- {id: 8, label: ARM_A, length: 0.16105840554697154, volume: 0.10340622005401165,
  height: 0.7114427860696516}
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
