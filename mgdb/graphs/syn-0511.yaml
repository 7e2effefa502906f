id: syn-0511
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17333441068952307, volume: 0.11003452500278427,
  height: 0.8286132812499999}
- {id: 1, label: BODY, length: 0.08354184357043326, volume: 0.18933066042989194, height: 0.6260416666666666}
- {id: 2, label: HEAD, length: 0.09328087685162968, volume: 0.12317630025615324, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.23728552999777514, volume: 0.24445929390800755,
  height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.17333441068952304, volume: 0.10457734714333443,
  height: 0.8286132812499999}
- {id: 5, label: LEG_A, length: 0.23922292820111588, volume: 0.22842187325982846,
  height: 0.2572408536585365}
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
