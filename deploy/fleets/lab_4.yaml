# Four Crazyflies in the lab, one Crazyradio each (radio://0..3/80/2M/E7E7E7E701..04), tracked by Motive as cf1..cf4
# on a 2 x 2 grid 1 m apart. Edit the Motive PC's address, then:
#   pogo fleet generate deploy/fleets/lab_4.yaml --out lab_4.launch.yaml && pogo launch lab_4.launch.yaml
fleet: lab-4
vehicles:
  count: 4
  first_id: 1
  rigid_body_name: "cf{id}"
layout:
  columns: 2
  spacing_m: 1.0
  origin_m: [-0.5, -0.5, 0.1]
  stand_offset_m: [0.0, -0.3]  # each vehicle's stand, from its spot: it starts and lands there
arena:
  margin_m: 0.5
  max_height_m: 2.0
radio:
  link: crazyradio
  address_base: E7E7E7E701
  channel: 80
  rate: 2M
  first_device: 0
  vehicles_per_radio: 1
  emulators: 1
mocap:
  server_address: 192.168.1.100
