id: syn-2733
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19344166335928936, volume: 0.12932507475437846,
  height: 0.8863636363636364}
- {id: 1, label: LEG_B, length: 0.24141505169405336, volume: 0.2419906023067065, height: 0.2549407114624505}
- {id: 2, label: BODY, length: 0.07256752176893319, volume: 0.1770610850064075, height: 0.6176948051948051}
- {id: 3, label: HEAD, length: 0.07719446863974348, volume: 0.07859888936351986, height: 0.8433919022154315}
- {id: 4, label: LEG_A, length: 0.22193963117869106, volume: 0.2502135839384878, height: 0.2724509533020172}
- {id: 5, label: ARM_A, length: 0.19344166335928942, volume: 0.12281076463049978,
  height: 0.8863636363636364}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
