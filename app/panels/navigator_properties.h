// The read-only properties the Navigator shows for a selected item: what the
// model file says about it, plus its current value where it has one.
#pragma once

#include <QString>
#include <utility>
#include <vector>

namespace kinesim {

class ModelDocument;

using PropertyList = std::vector<std::pair<QString, QString>>;

// `kind` is one of "model", "body", "joint", "coordinate", "marker",
// "muscle", "constraint"; `index` is the item's index in the model
// description (a coupler's for "constraint"). Empty for anything else.
PropertyList describeItem(const ModelDocument& document, const QString& kind, int index);

}  // namespace kinesim
