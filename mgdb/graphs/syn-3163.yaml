id: syn-3163
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: LEG_B, length: 0.23915834906279881, volume: 0.23004413855016081,
  height: 0.27195517030032396}
- {id: 1, label: BODY, length: 0.08022349609998723, volume: 0.20737637465399864, height: 0.6730681298582534}
- {id: 2, label: ARM_B, length: 0.17862617388719884, volume: 0.10885015336275902,
  height: 0.7444818555929668}
- {id: 3, label: HEAD, length: 0.07874361149792354, volume: 0.11505947482606418, height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.24883649575208847, volume: 0.24156504825316075,
  height: 0.26724279835390946}
- {id: 5, label: ARM_A, length: 0.17441187370000302, volume: 0.09710481035385649,
  height: 0.670899470899471}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
