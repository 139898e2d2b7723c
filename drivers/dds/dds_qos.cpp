#include "drivers/dds/dds_qos.hpp"

namespace robostral::dds {

QosPtr make_qos(QosProfile profile) {
  QosPtr qos(dds_create_qos());
  switch (profile) {
    case QosProfile::kRosDefault:
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 10);
      break;
    case QosProfile::kSensorData:
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 5);
      break;
    case QosProfile::kLatched:
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
  }
  dds_qset_durability(
      qos.get(), profile == QosProfile::kLatched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  return qos;
}

}  // namespace robostral::dds
