id: syn-3634
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.11158417279216903, volume: 0.09333577667827257,
  height: 0.8704730229120472}
- {id: 1, label: HEAD, length: 0.05982548625916509, volume: 0.016064992975383302,
  height: 0.967479674796748}
- {id: 2, label: LOWARM_A, length: 0.045787370185804366, volume: 0.02229552257039888,
  height: 0.99150036954915}
- {id: 3, label: LEG_B, length: 0.2036118781368445, volume: 0.2341335288009285, height: 0.39992257065427794}
- {id: 4, label: HEAD, length: 0.08753911908549486, volume: 0.10872884979536988, height: 0.8713414634146343}
- {id: 5, label: UNLABELED, length: 0.01019408519961378, volume: 0.0047645226314825,
  height: 0.7439024390243902}
- {id: 6, label: ARM_A, length: 0.15153673850918173, volume: 0.11007268951194187,
  height: 0.8253228120516497}
- {id: 7, label: BODY, length: 0.06159164626778993, volume: 0.1458066092480606, height: 0.6579111944965604}
- {id: 8, label: LEG_A, length: 0.220859761858364, volume: 0.26088815588540715, height: 0.2698071098358042}
- {id: 9, label: UNLABELED, length: 0.017582196166562772, volume: 0.0007940871052470834,
  height: 0.8323170731707317}
- {id: 10, label: UNLABELED, length: 0.02988754553900996, volume: 0.0031152647975077885,
  height: 0.8292682926829268}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 9]
- [6, 10]
- [7, 8]
- [9, 10]
