#pragma once
// A command's result: one JSON object on stdout with --json, else the same
// fields as an aligned human summary. One list of fields for both.

#include <Eigen/Core>

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

namespace sf::cli {

class Report {
public:
    void set(const QString& key, const QJsonValue& value) { fields_.insert(key, value); }
    const QJsonObject& fields() const { return fields_; }
    void print(bool json) const;

private:
    QJsonObject fields_;
};

QJsonArray toJson(const Eigen::Vector3d& v);

} // namespace sf::cli
