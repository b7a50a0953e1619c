#!/usr/bin/env bash
# Creates the DDS Security files of a secured dsim domain (Fast DDS's built-in plugins:
# PKI-DH authentication, Access-Permissions access control, AES-GCM-GMAC encryption):
#   DIR/ca.pem, DIR/ca_key.pem        the certificate authority (identities and permissions)
#   DIR/governance.xml                what the domain protects (signed copy in each identity)
#   DIR/<identity>/                   one per role and node: cert.pem, key.pem, ca.pem,
#                                     governance.p7s, permissions.xml and permissions.p7s
# Identities: sim_node_1 .. sim_node_N, predictor_node, sensor_source, render_node,
# sound_node, viewer (dsim echo, record, status, check), operator (may publish Command) and
# replay (dsim replay). Each may publish only what its role produces (see ROLES below);
# default DENY. A process given `--security DIR` picks DIR/<role>_<node-id>/ or DIR/<role>/.
# Usage: launch_scripts/make_certs.sh DIR [--nodes N (default 8)] [--days D (default 365)]
set -euo pipefail
dir="" nodes=8 days=365
while [ $# -gt 0 ]; do
  case "$1" in
    --nodes) nodes=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "make_certs.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
    *) [ -z "$dir" ] || { echo "make_certs.sh: one DIR only" >&2; exit 2; }; dir=$1; shift ;;
  esac
done
[ -n "$dir" ] || { echo "make_certs.sh: usage: make_certs.sh DIR [--nodes N] [--days D]" >&2; exit 2; }
case "$nodes" in ''|*[!0-9]*|0) echo "make_certs.sh: --nodes must be 1..255, got '$nodes'" >&2; exit 2 ;; esac
[ "$nodes" -le 255 ] || { echo "make_certs.sh: --nodes must be 1..255, got '$nodes'" >&2; exit 2; }
case "$days" in ''|*[!0-9]*|0) echo "make_certs.sh: --days must be a positive integer, got '$days'" >&2; exit 2 ;; esac
command -v openssl >/dev/null || { echo "make_certs.sh: needs openssl (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

# Topics each role may publish and subscribe to ("*": every topic). The lists come from the
# topic table (idl/topics.h, printed by `dsim topics --roles`); the roles granted every topic
# are set here: replay republishes any topic, viewer and operator may read every one.
source "$(dirname "$0")/common.sh"
dsim_ensure_binaries dsim
declare -A PUBLISH SUBSCRIBE
for role in sim_node predictor_node sensor_source render_node sound_node viewer operator replay; do
  PUBLISH[$role]="" SUBSCRIBE[$role]=""
done
while read -r role what list; do
  [ -n "${PUBLISH[$role]+set}" ] || { echo "make_certs.sh: dsim topics names an unknown role '$role'" >&2; exit 1; }
  case "$what" in
    publish) PUBLISH[$role]=$list ;;
    subscribe) SUBSCRIBE[$role]=$list ;;
    *) echo "make_certs.sh: unexpected line from dsim topics --roles: $role $what $list" >&2; exit 1 ;;
  esac
done < <("$DSIM_BIN/dsim" topics --roles)
PUBLISH[replay]="*"
SUBSCRIBE[viewer]="*"
SUBSCRIBE[operator]="*"

quiet() { "$@" >/dev/null 2>&1 || { echo "make_certs.sh: failed: $*" >&2; "$@"; exit 1; }; }

if [ ! -f "$dir/ca.pem" ] || [ ! -f "$dir/ca_key.pem" ]; then
  quiet openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 -days "$days" \
    -keyout "$dir/ca_key.pem" -out "$dir/ca.pem" -subj "/O=dsim/CN=dsim CA"
fi

now=$(date -u +%Y-%m-%dT%H:%M:%S)
until=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
quiet openssl smime -sign -in "$dir/governance.xml" -text -out "$dir/governance.p7s" \
  -signer "$dir/ca.pem" -inkey "$dir/ca_key.pem"

topic_list() {  # topic_list "A B C": <topic> elements ("*" stays a pattern, not a glob)
  local t ts
  read -ra ts <<<"$1"
  for t in "${ts[@]}"; do printf '              <topic>%s</topic>\n' "$t"; done
}

make_identity() {  # make_identity NAME ROLE
  local name=$1 role=$2 out="$dir/$1"
  mkdir -p "$out"
  quiet openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -keyout "$out/key.pem" -out "$out/req.pem" -subj "/O=dsim/CN=$name"
  quiet openssl x509 -req -in "$out/req.pem" -CA "$dir/ca.pem" -CAkey "$dir/ca_key.pem" -CAcreateserial \
    -days "$days" -sha256 -out "$out/cert.pem"
  rm -f "$out/req.pem"
  chmod 600 "$out/key.pem"
  cp "$dir/ca.pem" "$out/ca.pem"
  cp "$dir/governance.p7s" "$out/governance.p7s"
  local rules=""
  if [ -n "${PUBLISH[$role]}" ]; then
    rules+="          <publish>
            <topics>
$(topic_list "${PUBLISH[$role]}")
            </topics>
          </publish>
"
  fi
  if [ -n "${SUBSCRIBE[$role]}" ]; then
    rules+="          <subscribe>
            <topics>
$(topic_list "${SUBSCRIBE[$role]}")
            </topics>
          </subscribe>
"
  fi
  cat >"$out/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name,O=dsim</subject_name>
      <validity><not_before>$now</not_before><not_after>$until</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
$rules      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  quiet openssl smime -sign -in "$out/permissions.xml" -text -out "$out/permissions.p7s" \
    -signer "$dir/ca.pem" -inkey "$dir/ca_key.pem"
}

for k in $(seq 1 "$nodes"); do make_identity "sim_node_$k" sim_node; done
for role in predictor_node sensor_source render_node sound_node viewer operator replay; do make_identity "$role" "$role"; done
echo "make_certs.sh: CA, governance and $(( nodes + 7 )) identities in $dir" >&2
